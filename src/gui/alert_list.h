#pragma once

#include "core/alert/bridge_alerts.h"

#include <functional>
#include <memory>
#include <optional>

#include <QMetaType>
#include <QString>
#include <QWidget>

class QSortFilterProxyModel;

namespace Ui {
class AlertList;
}

namespace lookout::gui {

class AlertListModel;

// The alert list (issue 19, a dock beside the target table; ui/alert_list.ui): per alert its
// IEC 62923-1 priority symbol (flashing while unacknowledged), the time it was raised, its
// text and state, alarms first; Acknowledge (the selected alert, else the first
// unacknowledged one), Acknowledge all, Silence. It only asks: the commands go to the
// processing thread (CommandRequested), and the alerts it shows come back from there.
class AlertList : public QWidget {
  Q_OBJECT

 public:
  explicit AlertList(QWidget* parent = nullptr);
  ~AlertList() override;

  void SetAlerts(const AlertSnapshot& snapshot);
  const AlertSnapshot& snapshot() const { return snapshot_; }
  void Clear() { SetAlerts({}); }
  // The flash's phase for the unacknowledged alerts' symbols.
  void SetFlashOn(bool on);
  // How a raised time reads (AlertListModel::SetTimeFormatter).
  void SetTimeFormatter(std::function<QString(double time_s)> format);
  // The silence time the Silence button names (AlertOptions::silence_s).
  void SetSilenceSeconds(double silence_s);
  // Empty while sound works; else why it is off ("no audio output device").
  void SetSoundOffReason(const QString& reason);

  AlertListModel* model() const { return model_; }
  // What Acknowledge acts on: the selected alert when it can be acknowledged here, else the
  // first unacknowledged alarm or warning in the list's order; nullopt when there is none.
  std::optional<AlertKey> AcknowledgeTarget() const;
  // Selects the row of `key` (tests, and a click on an alerted target elsewhere).
  void Select(const AlertKey& key);
  QString summary_text() const;

 public slots:
  void AcknowledgeSelected();
  void AcknowledgeAll();
  void Silence();

 signals:
  void CommandRequested(const lookout::AlertCommand& command);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void UpdateControls();
  std::optional<AlertKey> SelectedKey() const;

  std::unique_ptr<Ui::AlertList> ui_;  // ui/alert_list.ui
  AlertListModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  AlertSnapshot snapshot_;
  QString sound_off_;
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(lookout::AlertCommand)
