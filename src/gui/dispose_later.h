#pragma once

#include <memory>

#include <QThreadPool>

namespace lookout::gui {

// Destroys `object` on a thread of Qt's global pool: for objects whose destructor waits for a
// thread of theirs (a camera read in progress), which the GUI thread must not (GUIDE §3).
// QCoreApplication waits for the global pool when it is destroyed, so nothing is left running.
template <typename T>
void DisposeLater(std::unique_ptr<T> object) {
  if (!object) return;
  T* raw = object.release();
  QThreadPool::globalInstance()->start([raw] { delete raw; });
}

}  // namespace lookout::gui
