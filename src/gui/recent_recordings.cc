#include "gui/recent_recordings.h"

#include "gui/settings.h"

#include <QAction>
#include <QDir>
#include <QMenu>
#include <QSettings>

namespace lookout::gui {

RecentRecordings::RecentRecordings(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) {
  Rebuild();
}

QStringList RecentRecordings::dirs() const {
  return QSettings().value(settings::kRecentRecordings).toStringList();
}

void RecentRecordings::Add(const QString& dir) {
  QStringList list = dirs();
  list.removeAll(dir);
  list.prepend(dir);
  while (list.size() > settings::kRecentRecordingsMax) list.removeLast();
  QSettings().setValue(settings::kRecentRecordings, list);
  Rebuild();
}

void RecentRecordings::Rebuild() {
  menu_->clear();
  const QStringList list = dirs();
  for (int i = 0; i < list.size(); ++i) {
    const QString dir = list[i];
    // &1 … &8: keyboard accelerators in the menu.
    QAction* action =
        menu_->addAction(QStringLiteral("&%1  %2").arg(i + 1).arg(QDir::toNativeSeparators(dir)));
    connect(action, &QAction::triggered, this, [this, dir] { emit OpenRequested(dir); });
  }
  if (list.isEmpty()) menu_->addAction(tr("(none yet)"))->setEnabled(false);
  menu_->setEnabled(true);
}

}  // namespace lookout::gui
