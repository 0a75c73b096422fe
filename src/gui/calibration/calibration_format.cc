#include "gui/calibration/calibration_format.h"

#include <QObject>

namespace lookout::gui {
namespace {

QString Num(double value, int decimals) { return QString::number(value, 'f', decimals); }

}  // namespace

QString DistortionText(const Distortion& d) {
  switch (d.model) {
    case DistortionModel::kNone:
      return QObject::tr("none");
    case DistortionModel::kRadialCorrective:
      return QObject::tr("radial (Eq. 2-34) k1 %1, k2 %2")
          .arg(d.k1, 0, 'g', 4)
          .arg(d.k2, 0, 'g', 4);
    case DistortionModel::kOpenCV:
      return QObject::tr("OpenCV k1 %1, k2 %2, p1 %3, p2 %4, k3 %5")
          .arg(d.k1, 0, 'g', 4)
          .arg(d.k2, 0, 'g', 4)
          .arg(d.p1, 0, 'g', 3)
          .arg(d.p2, 0, 'g', 3)
          .arg(d.k3, 0, 'g', 3);
  }
  return {};
}

QString IntrinsicsHtml(const Intrinsics& k, const Distortion& d) {
  return QObject::tr(
             "<table cellspacing='4'>"
             "<tr><td>K</td><td align='right'>%1</td><td align='right'>%2</td>"
             "<td align='right'>%3</td></tr>"
             "<tr><td></td><td align='right'>0</td><td align='right'>%4</td>"
             "<td align='right'>%5</td></tr>"
             "<tr><td></td><td align='right'>0</td><td align='right'>0</td>"
             "<td align='right'>1</td></tr></table>"
             "field of view %6° · lens: %7")
      .arg(Num(k.alpha_u, 2), Num(k.beta, 2), Num(k.u0, 2), Num(k.alpha_v, 2), Num(k.v0, 2),
           Num(k.HfovDeg(), 2), DistortionText(d));
}

QString PoseHtml(const CameraCalibration& c) {
  const RigCamera& cam = c.camera;
  return QObject::tr(
             "φx %1°, φy %2°, φz %3° (± %4, %5, %6)<br>"
             "T %7, %8, %9 m (± %10, %11, %12)<br>"
             "residual RMS %13 px over %14 points, %15 outliers (%16)")
      .arg(Num(cam.phi_deg.x(), 4), Num(cam.phi_deg.y(), 4), Num(cam.phi_deg.z(), 4))
      .arg(Num(c.sigma_phi_deg.x(), 4), Num(c.sigma_phi_deg.y(), 4), Num(c.sigma_phi_deg.z(), 4))
      .arg(Num(cam.position_ship_m.x(), 3), Num(cam.position_ship_m.y(), 3),
           Num(cam.position_ship_m.z(), 3))
      .arg(Num(c.sigma_position_m.x(), 3), Num(c.sigma_position_m.y(), 3),
           Num(c.sigma_position_m.z(), 3))
      .arg(Num(c.rms_px, 3))
      .arg(c.residuals.size())
      .arg(c.outliers)
      .arg(QString::fromStdString(c.method));
}

}  // namespace lookout::gui
