#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;

namespace lookout::gui {

// The File ▸ Open recent menu, kept in QSettings (settings::kRecentRecordings).
class RecentRecordings : public QObject {
  Q_OBJECT

 public:
  RecentRecordings(QMenu* menu, QObject* parent);

  // Puts `dir` first (once), drops the oldest beyond the maximum.
  void Add(const QString& dir);
  QStringList dirs() const;

 signals:
  void OpenRequested(const QString& dir);

 private:
  void Rebuild();

  QMenu* menu_;
};

}  // namespace lookout::gui
