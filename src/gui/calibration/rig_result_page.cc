#include "gui/calibration/rig_result_page.h"

#include "core/geometry/error_model.h"
#include "core/geometry/rig_io.h"
#include "core/util/units.h"
#include "gui/calibration/calibration_format.h"
#include "gui/calibration/line_plot.h"
#include "gui/display_colors.h"

#include <cmath>

#include "ui_rig_result_page.h"
#include <QDir>
#include <QFileDialog>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>

namespace lookout::gui {

RigResultPage::RigResultPage(PairCalibrationState* state, QWidget* parent)
    : QWizardPage(parent), state_(state), ui_(std::make_unique<Ui::RigResultPage>()) {
  ui_->setupUi(this);
  setFinalPage(true);
  QTableWidget* errors = ui_->errors;
  errors->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  errors->setMaximumHeight(errors->horizontalHeader()->sizeHint().height() +
                           3 * errors->verticalHeader()->defaultSectionSize() + 6);
  ui_->plot->SetAxes(tr("NM"), tr("m"), 0.5, true);

  connect(ui_->save, &QPushButton::clicked, this, &RigResultPage::ChooseAndSave);
  connect(ui_->apply, &QPushButton::clicked, this, [this] {
    if (saved_path_.isEmpty()) ChooseAndSave();
    if (!saved_path_.isEmpty()) emit ApplyRequested(saved_path_);
  });
  connect(ui_->name, &QLineEdit::textChanged, this, [this](const QString& text) {
    if (rig_) rig_->name = text.toStdString();
    saved_path_.clear();
  });
}

RigResultPage::~RigResultPage() = default;

void RigResultPage::initializePage() {
  rig_.reset();
  report_.reset();
  saved_path_.clear();
  ui_->message->clear();
  const auto& left = state_->camera(Side::kLeft).calibration;
  const auto& right = state_->camera(Side::kRight).calibration;
  if (!left || !right) {
    ui_->message->setText(tr("Both cameras need their surveyed points first."));
    ui_->save->setEnabled(false);
    ui_->apply->setEnabled(false);
    return;
  }
  try {
    rig_ = ComposeRig(*left, *right, ui_->name->text().toStdString());
    report_ = ReportRig(*left, *right);
  } catch (const std::exception& e) {
    rig_.reset();
    ui_->message->setText(QString::fromStdString(e.what()));
  }
  ui_->save->setEnabled(rig_.has_value());
  ui_->apply->setEnabled(rig_.has_value());
  if (!rig_ || !report_) return;

  ui_->cameras->setText(
      tr("<b>Left camera</b><br>%1<br>%2<br><br><b>Right camera</b><br>%3<br>%4")
          .arg(IntrinsicsHtml(rig_->left.intrinsics, rig_->left.distortion), PoseHtml(*left),
               IntrinsicsHtml(rig_->right.intrinsics, rig_->right.distortion), PoseHtml(*right)));
  const RigCalibrationReport& r = *report_;
  ui_->summary->setText(tr("<b>Baseline %1 m</b>, height %2 m above the waterline<br>"
                           "right from left: φx %3°, φy %4°, φz %5°<br>"
                           "relative yaw ± %6° = ± %7 px of disparity (focal %8 px)<br>"
                           "range error 1-σ, matching ± %9 px:")
                            .arg(r.baseline_m, 0, 'f', 3)
                            .arg(rig_->HeightM(), 0, 'f', 2)
                            .arg(r.relative_phi_deg.x(), 0, 'f', 4)
                            .arg(r.relative_phi_deg.y(), 0, 'f', 4)
                            .arg(r.relative_phi_deg.z(), 0, 'f', 4)
                            .arg(r.sigma_relative_yaw_deg, 0, 'f', 4)
                            .arg(r.sigma_disparity_px, 0, 'f', 3)
                            .arg(r.focal_px, 0, 'f', 1)
                            .arg(r.matching_error_px, 0, 'f', 2));
  const double ranges_nm[] = {0.5, 1.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    const auto at = RangeErrorAt(r, ranges_nm[i] * kNauticalMileM);
    const QStringList cells = {
        tr("%1 NM").arg(ranges_nm[i]), QString::number(at.calibration_m, 'f', 1),
        QString::number(at.matching_m, 'f', 1),
        tr("%1 (%2 %)").arg(at.total_m, 0, 'f', 1).arg(100.0 * at.total_m / at.range_m, 0, 'f', 1)};
    for (int c = 0; c < 4; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      ui_->errors->setItem(i, c, item);
    }
  }
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  std::vector<LinePlot::Series> series = {{tr("calibration"), colors.cpa, {}, Qt::DashLine},
                                          {tr("matching"), colors.salient_falling, {}, Qt::DotLine},
                                          {tr("total"), colors.target, {}, Qt::SolidLine}};
  for (int i = 0; i <= 40; ++i) {
    const double nm = 2.0 * i / 40.0;
    const auto at = RangeErrorAt(r, nm * kNauticalMileM);
    series[0].points.emplace_back(nm, at.calibration_m);
    series[1].points.emplace_back(nm, at.matching_m);
    series[2].points.emplace_back(nm, at.total_m);
  }
  ui_->plot->SetSeries(std::move(series));
}

void RigResultPage::ChooseAndSave() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save the rig calibration"),
                                   QDir::home().filePath(QStringLiteral("calibration.yaml")),
                                   tr("Rig files (*.yaml);;All files (*)"));
  if (!path.isEmpty()) SaveTo(path);
}

bool RigResultPage::SaveTo(const QString& path) {
  if (!rig_) return false;
  try {
    SaveRig(*rig_, path.toStdString());
  } catch (const std::exception& e) {
    ui_->message->setText(QString::fromStdString(e.what()));
    return false;
  }
  saved_path_ = path;
  ui_->message->setText(tr("Saved to %1").arg(QDir::toNativeSeparators(path)));
  return true;
}

QString RigResultPage::message() const { return ui_->message->text(); }

QTableWidget* RigResultPage::error_table() const { return ui_->errors; }

}  // namespace lookout::gui
