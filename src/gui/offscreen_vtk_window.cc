#include "gui/offscreen_vtk_window.h"

#include "gui/glx_probe.h"

#include <cmath>

#include <QtGlobal>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace lookout::gui {
namespace {

// Empty when VTK can draw here, else why not; logged once, when first asked.
const QString& GlxProblemOnce() {
  static const QString problem = [] {
    const QString why = QString::fromStdString(GlxProblem());
    if (!why.isEmpty()) qWarning("lookout-gui: the plan view is unavailable: %s", qPrintable(why));
    return why;
  }();
  return problem;
}

}  // namespace

OffscreenVtkWindow::OffscreenVtkWindow() : error_(GlxProblemOnce()) {
  if (!error_.isEmpty()) return;
  window_ = vtkSmartPointer<vtkRenderWindow>::New();  // the GLX one; its context comes later
  window_->SetOffScreenRendering(true);
  // No multisampling and no FXAA: on software OpenGL (Xvfb, bridge PCs without a GPU driver)
  // 8x MSAA doubles the draw time and FXAA triples it (bench/plan_view_bench.cc).
  window_->SetMultiSamples(0);
  pixels_ = vtkSmartPointer<vtkUnsignedCharArray>::New();
}

OffscreenVtkWindow::~OffscreenVtkWindow() = default;

void OffscreenVtkWindow::AddRenderer(vtkRenderer* renderer) {
  if (window_) window_->AddRenderer(renderer);
}

QImage OffscreenVtkWindow::Render(const QSize& size_px, double device_pixel_ratio) {
  if (!window_ || size_px.isEmpty()) return {};
  const int w = size_px.width();
  const int h = size_px.height();
  window_->SetSize(w, h);
  // VTK sizes text in points at this DPI: 72 makes a point one pixel at ratio 1.
  window_->SetDPI(static_cast<int>(std::lround(72.0 * device_pixel_ratio)));
  window_->Render();
  // Reading the pixels back also waits for the draw to finish.
  if (!window_->GetRGBACharPixelData(0, 0, w - 1, h - 1, /*front=*/1, pixels_)) return {};
  // OpenGL's rows run bottom-up, and its alpha is not drawn (0): RGBX, flipped. RGB32 is the
  // backing store's own format, so painting it is a copy.
  const QImage bottom_up(pixels_->GetPointer(0), w, h, w * 4, QImage::Format_RGBX8888);
  QImage image = bottom_up.convertToFormat(QImage::Format_RGB32).mirrored();
  image.setDevicePixelRatio(device_pixel_ratio);
  return image;
}

}  // namespace lookout::gui
