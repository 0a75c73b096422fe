#include "gui/plan_batch.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

namespace lookout::gui {

PlanBatch::PlanBatch(Kind kind, double depth, float width_px)
    : kind_(kind),
      depth_(depth),
      width_px_(width_px),
      points_(vtkSmartPointer<vtkPoints>::New()),
      cells_(vtkSmartPointer<vtkCellArray>::New()),
      colors_(vtkSmartPointer<vtkUnsignedCharArray>::New()),
      data_(vtkSmartPointer<vtkPolyData>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
  colors_->SetNumberOfComponents(3);
  data_->SetPoints(points_);
  if (kind_ == Kind::kLines) {
    data_->SetLines(cells_);
  } else {
    data_->SetVerts(cells_);
  }
  data_->GetCellData()->SetScalars(colors_);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data_);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();  // the bytes are the colours, no lookup table
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetLighting(false);
  SetDevicePixelRatio(1.0);
}

PlanBatch::~PlanBatch() = default;

void PlanBatch::SetDevicePixelRatio(double ratio) {
  const float width = width_px_ * static_cast<float>(ratio);
  if (kind_ == Kind::kLines) {
    actor_->GetProperty()->SetLineWidth(width);
  } else {
    actor_->GetProperty()->SetPointSize(width);
  }
}

void PlanBatch::Clear() {
  points_->Reset();
  cells_->Reset();
  colors_->Reset();
}

void PlanBatch::AddColor(const QColor& color) {
  const unsigned char rgb[3] = {static_cast<unsigned char>(color.red()),
                                static_cast<unsigned char>(color.green()),
                                static_cast<unsigned char>(color.blue())};
  colors_->InsertNextTypedTuple(rgb);
}

void PlanBatch::Add(const Polyline& line, const QColor& color) {
  if (line.size() < 2) return;
  cells_->InsertNextCell(static_cast<vtkIdType>(line.size()));
  for (const Eigen::Vector2d& p : line) {
    cells_->InsertCellPoint(points_->InsertNextPoint(p.x(), p.y(), depth_));
  }
  AddColor(color);
}

void PlanBatch::Add(const std::vector<Polyline>& lines, const QColor& color) {
  for (const Polyline& line : lines) Add(line, color);
}

void PlanBatch::AddDot(const Eigen::Vector2d& at, const QColor& color) {
  const vtkIdType id = points_->InsertNextPoint(at.x(), at.y(), depth_);
  cells_->InsertNextCell(1, &id);
  AddColor(color);
}

void PlanBatch::Commit() {
  points_->Modified();
  cells_->Modified();
  colors_->Modified();
  data_->Modified();
}

}  // namespace lookout::gui
