#pragma once

#include "gui/plan_symbols.h"

#include <vector>

#include <QColor>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkCellArray;
class vtkPoints;
class vtkPolyData;
class vtkUnsignedCharArray;

namespace lookout::gui {

// Many lines (or dots) of many colours as one VTK actor, so the plan view draws all targets
// in a few draw calls however many there are. Rebuilt from scratch on every change.
class PlanBatch {
 public:
  enum class Kind { kLines, kDots };
  // `depth` orders batches drawn on the same plane: larger is on top.
  PlanBatch(Kind kind, double depth, float width_px);
  ~PlanBatch();

  void Clear();
  void Add(const Polyline& line, const QColor& color);
  void Add(const std::vector<Polyline>& lines, const QColor& color);
  void AddDot(const Eigen::Vector2d& at, const QColor& color);
  // Hands the new geometry to VTK; call after the Add()s.
  void Commit();
  // Keeps lines and dots `width_px` widget pixels wide when each is `ratio` device pixels.
  void SetDevicePixelRatio(double ratio);

  vtkActor* actor() const { return actor_; }

 private:
  void AddColor(const QColor& color);

  Kind kind_;
  double depth_;
  float width_px_;
  vtkSmartPointer<vtkPoints> points_;
  vtkSmartPointer<vtkCellArray> cells_;
  vtkSmartPointer<vtkUnsignedCharArray> colors_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace lookout::gui
