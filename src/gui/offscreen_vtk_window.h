#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <vtkSmartPointer.h>

class vtkRenderWindow;
class vtkRenderer;
class vtkUnsignedCharArray;

namespace lookout::gui {

// A VTK render window that draws into memory (an offscreen framebuffer of its own GLX
// context) and hands the picture back as a QImage, for a plain QWidget to paint. Nothing of
// it is on screen, so the Qt window around it stays on the raster backing store.
class OffscreenVtkWindow {
 public:
  // Checks once per process that the X display offers GLX; creates no OpenGL context yet.
  OffscreenVtkWindow();
  ~OffscreenVtkWindow();
  OffscreenVtkWindow(const OffscreenVtkWindow&) = delete;
  OffscreenVtkWindow& operator=(const OffscreenVtkWindow&) = delete;

  // False when this display gives no OpenGL: then Render() returns a null image and
  // error() says why.
  bool available() const { return window_ != nullptr; }
  const QString& error() const { return error_; }

  void AddRenderer(vtkRenderer* renderer);
  // Draws the scene `size_px` device pixels large and returns it, top row first, with
  // `device_pixel_ratio` set so that it paints at size_px / device_pixel_ratio.
  QImage Render(const QSize& size_px, double device_pixel_ratio);

 private:
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkUnsignedCharArray> pixels_;  // reused: no allocation per frame
  QString error_;
};

}  // namespace lookout::gui
