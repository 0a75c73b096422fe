#pragma once

#include "core/alert/alert.h"
#include "gui/display_colors.h"

#include <functional>
#include <vector>

#include <QAbstractTableModel>
#include <QString>

namespace lookout::gui {

// The alerts not normal as rows of the alert list, one per alert (identifier and instance),
// updated in place frame by frame so the selection survives. Rows keep the order they came
// in; kRankRole gives the engine's order (alarms first, newest first) for a sorting proxy.
class AlertListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kPriority, kTime, kText, kState, kColumnCount };
  // The row's position in the engine's order, for sorting.
  static constexpr int kRankRole = Qt::UserRole;
  // The alert's identifier and instance, in any column.
  static constexpr int kIdentifierRole = Qt::UserRole + 1;
  static constexpr int kInstanceRole = Qt::UserRole + 2;

  using QAbstractTableModel::QAbstractTableModel;

  // `alerts` in the engine's order (AlertManager::Current).
  void SetAlerts(const std::vector<Alert>& alerts);
  const std::vector<Alert>& alerts() const { return alerts_; }
  // The alert of `key`, or null.
  const Alert* Find(const AlertKey& key) const;
  // How the time an alert was raised reads: the recording's time, or live the wall clock.
  // Default: minutes and seconds of the frame time.
  void SetTimeFormatter(std::function<QString(double time_s)> format);
  // The flash's phase: unacknowledged alerts' symbols are lit or dark.
  void SetFlashOn(bool on);
  bool flash_on() const { return flash_on_; }
  // The palette changed: symbols are drawn again.
  void RefreshColors();

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  int RowOf(const AlertKey& key) const;

  std::vector<Alert> alerts_;  // in row order
  std::vector<int> ranks_;     // each row's place in the engine's order
  std::function<QString(double)> format_time_;
  bool flash_on_ = true;
};

// "m:ss" of a frame time (the recording's clock), "h:mm:ss" past an hour.
QString FormatAlertTime(double time_s);

}  // namespace lookout::gui
