#pragma once

#include <QObject>

namespace lookout::gui {

// The selected target's number (0: none), shared by the video, the plan view and the table so
// a selection in one shows in all.
class TargetSelection : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  int selected_id() const { return id_; }

 public slots:
  void Select(int id) {
    if (id == id_) return;
    id_ = id;
    emit Changed(id_);
  }

 signals:
  void Changed(int id);

 private:
  int id_ = 0;
};

}  // namespace lookout::gui
