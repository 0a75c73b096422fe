#include "gui/calibration/hull_click_page.h"

#include "core/calib/corner_refine.h"
#include "core/sim/hull_markers.h"
#include "gui/calibration/calibration_inputs.h"
#include "gui/calibration/click_image_view.h"
#include "gui/calibration/point_table.h"
#include "gui/display_colors.h"
#include "gui/image_convert.h"

#include "ui_hull_click_page.h"
#include <QFileDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>

namespace lookout::gui {
namespace {

constexpr int kColumnName = 0;
constexpr int kColumnU = 4;
constexpr int kColumnTemplate = 6;
constexpr int kTemplateZoom = 5;

}  // namespace

HullClickPage::HullClickPage(HullWizardState* state, Side side, QWidget* parent)
    : QWizardPage(parent), state_(state), side_(side), ui_(std::make_unique<Ui::HullClickPage>()) {
  ui_->setupUi(this);
  setTitle(title().arg(side == Side::kLeft ? tr("left") : tr("right")));
  SetUpPointTable(ui_->table);
  ui_->splitter->setSizes({760, 560});

  connect(ui_->image, &ClickImageView::ImageClicked, this, &HullClickPage::ClickPixel);
  connect(ui_->table, &QTableWidget::cellChanged, this, &HullClickPage::OnCellEdited);
  connect(ui_->table, &QTableWidget::itemSelectionChanged, this, [this] {
    UpdateMarks();
    ShowTemplate();
  });
  connect(ui_->load, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Survey (name,x_m,y_m,z_m)"), {},
                                                      tr("CSV (*.csv);;All files (*)"));
    if (!path.isEmpty()) LoadSurvey(path);
  });
  connect(ui_->add, &QPushButton::clicked, this, [this] {
    AddPoint(tr("hull%1").arg(state_->points.size() + 1), Eigen::Vector3d::Zero());
  });
  connect(ui_->clear, &QPushButton::clicked, this, [this] {
    const int r = ui_->table->currentRow();
    if (r < 0 || r >= static_cast<int>(state_->points.size())) return;
    state_->points[r].pixel[static_cast<int>(side_)].reset();
    FillTable();
    UpdateMarks();
    emit completeChanged();
  });
}

HullClickPage::~HullClickPage() = default;

void HullClickPage::initializePage() {
  if (generation_ != state_->generation) {
    generation_ = state_->generation;
    ui_->image->SetImage(MatToQImage(state_->frame[static_cast<int>(side_)]));
  }
  FillTable();  // the other camera's page may have added points
  UpdateMarks();
  ShowTemplate();
}

void HullClickPage::AddPoint(const QString& name, const Eigen::Vector3d& position_ship_m) {
  state_->points.push_back({name.toStdString(), position_ship_m, {}, {}});
  FillTable();
  ui_->table->selectRow(static_cast<int>(state_->points.size()) - 1);
}

bool HullClickPage::LoadSurvey(const QString& path) {
  try {
    for (const SurveyedPoint& p : lookout::LoadSurvey(path.toStdString())) {
      bool known = false;
      for (HullPointDraft& d : state_->points) {
        if (d.name == p.name) {
          d.position_ship_m = p.position_m;
          known = true;
        }
      }
      if (!known) state_->points.push_back({p.name, p.position_m, {}, {}});
    }
  } catch (const std::exception& e) {
    SetMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  FillTable();
  UpdateMarks();
  return true;
}

bool HullClickPage::SelectPoint(const QString& name) {
  for (int r = 0; r < static_cast<int>(state_->points.size()); ++r) {
    if (QString::fromStdString(state_->points[r].name) == name) {
      ui_->table->selectRow(r);
      return true;
    }
  }
  return false;
}

void HullClickPage::ClickPixel(const QPointF& image_px) {
  const int r = ui_->table->currentRow();
  const int s = static_cast<int>(side_);
  if (r < 0 || r >= static_cast<int>(state_->points.size())) {
    SetMessage(tr("Add a point (or select one) first."), true);
    return;
  }
  HullPointDraft& point = state_->points[r];
  const cv::Mat& frame = state_->frame[s];
  const Eigen::Vector2d click(image_px.x(), image_px.y());
  const std::optional<Eigen::Vector2d> corner = RefineCorner(frame, click);
  point.pixel[s] = corner ? *corner : click;
  TemplateCheckOptions options;
  options.search_radius_px = HullPointOptions{}.search_radius_px;
  point.check[s] = CheckTemplateDistinctiveness(
      frame, HullTemplateRect(*point.pixel[s], state_->template_half_px), options);
  QString text = corner ? QString() : tr("No corner near the click: the click itself is used. ");
  if (!point.check[s].distinct) text += QString::fromStdString(point.check[s].reason);
  SetMessage(text, !text.isEmpty());
  FillTable();
  UpdateMarks();
  ShowTemplate();
  emit completeChanged();
}

void HullClickPage::FillTable() {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const int s = static_cast<int>(side_);
  filling_ = true;
  const int selected = ui_->table->currentRow();
  ui_->table->setRowCount(static_cast<int>(state_->points.size()));
  for (int r = 0; r < static_cast<int>(state_->points.size()); ++r) {
    const HullPointDraft& p = state_->points[r];
    ui_->table->setItem(r, kColumnName, new QTableWidgetItem(QString::fromStdString(p.name)));
    for (int a = 0; a < 3; ++a) {
      auto* item = new QTableWidgetItem(QString::number(p.position_ship_m[a], 'f', 3));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      ui_->table->setItem(r, 1 + a, item);
    }
    for (int a = 0; a < 2; ++a) {
      auto* item =
          new QTableWidgetItem(p.pixel[s] ? QString::number((*p.pixel[s])[a], 'f', 2) : QString());
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      ui_->table->setItem(r, kColumnU + a, item);
    }
    QString verdict;
    QColor color = palette().color(QPalette::Text);
    if (p.pixel[s]) {
      const double rival = p.check[s].second_peak;
      verdict = !p.check[s].distinct ? tr("ambiguous (%1)").arg(rival, 0, 'f', 2)
                : rival < -0.5       ? tr("distinct (no rival)")
                                     : tr("distinct (%1)").arg(rival, 0, 'f', 2);
      color = p.check[s].distinct ? colors.target : colors.target_lost;
    }
    auto* item = new QTableWidgetItem(verdict);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    item->setForeground(color);
    item->setToolTip(tr("Best correlation of the template elsewhere within the tracker's search"));
    ui_->table->setItem(r, kColumnTemplate, item);
  }
  if (selected >= 0 && selected < ui_->table->rowCount()) ui_->table->selectRow(selected);
  filling_ = false;
}

void HullClickPage::OnCellEdited(int r, int column) {
  if (filling_ || r < 0 || r >= static_cast<int>(state_->points.size())) return;
  HullPointDraft& p = state_->points[r];
  const QString text = ui_->table->item(r, column)->text().trimmed();
  if (column == kColumnName) {
    p.name = text.toStdString();
    return;
  }
  bool ok = false;
  const double value = text.toDouble(&ok);
  if (ok && column >= 1 && column <= 3) {
    p.position_ship_m[column - 1] = value;
    UpdateMarks();
  } else if (!ok) {
    SetMessage(tr("'%1' is not a number.").arg(text), true);
  }
}

void HullClickPage::UpdateMarks() {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const int s = static_cast<int>(side_);
  const Camera camera = state_->rig.camera(side_).InShip();
  const int selected = ui_->table->currentRow();
  std::vector<ClickImageView::Mark> marks;
  for (int r = 0; r < static_cast<int>(state_->points.size()); ++r) {
    const HullPointDraft& p = state_->points[r];
    ClickImageView::Mark mark;
    mark.label = QString::fromStdString(p.name);
    if (p.pixel[s]) {
      mark.image_px = QPointF(p.pixel[s]->x(), p.pixel[s]->y());
      mark.color = p.check[s].distinct ? colors.target_box : colors.target_lost;
    } else if (p.position_ship_m.norm() > 0.0) {
      // Where the rig's calibration puts it: a hint for the click.
      const std::optional<Eigen::Vector2d> px = camera.Project(p.position_ship_m);
      if (!px) continue;
      mark.image_px = QPointF(px->x(), px->y());
      mark.color = colors.trail;
      mark.shape = ClickImageView::Mark::Shape::kCircle;
      mark.label += tr(" (expected)");
    } else {
      continue;
    }
    marks.push_back(mark);
    if (r == selected) {
      mark.shape = ClickImageView::Mark::Shape::kSquare;
      mark.color = colors.selected;
      mark.label.clear();
      marks.push_back(mark);
    }
  }
  ui_->image->SetMarks(std::move(marks));
}

void HullClickPage::ShowTemplate() {
  const int r = ui_->table->currentRow();
  const int s = static_cast<int>(side_);
  ui_->template_preview->clear();
  ui_->check->clear();
  if (r < 0 || r >= static_cast<int>(state_->points.size()) || !state_->points[r].pixel[s]) return;
  const HullPointDraft& p = state_->points[r];
  const cv::Mat& frame = state_->frame[s];
  const cv::Rect rect = HullTemplateRect(*p.pixel[s], state_->template_half_px) &
                        cv::Rect(0, 0, frame.cols, frame.rows);
  if (rect.area() == 0) return;
  const QImage patch = MatToQImage(frame(rect).clone());
  ui_->template_preview->setPixmap(
      QPixmap::fromImage(patch.scaled(patch.size() * kTemplateZoom))
          .scaled(ui_->template_preview->size(), Qt::KeepAspectRatio, Qt::FastTransformation));
  const TemplateDistinctiveness& c = p.check[s];
  const QString rival = c.second_peak < -0.5
                            ? tr("no other peak within the tracker's search")
                            : tr("second best match %1 (below %2: distinct)")
                                  .arg(c.second_peak, 0, 'f', 2)
                                  .arg(TemplateCheckOptions{}.max_second_peak, 0, 'f', 2);
  ui_->check->setText(c.distinct ? tr("<b>Template %1×%1 px</b><br>contrast %2 grey levels<br>%3")
                                       .arg(rect.width)
                                       .arg(c.contrast, 0, 'f', 1)
                                       .arg(rival)
                                 : tr("<b>Template %1×%1 px</b><br>%2")
                                       .arg(rect.width)
                                       .arg(QString::fromStdString(c.reason).toHtmlEscaped()));
}

void HullClickPage::SetMessage(const QString& text, bool error) {
  ShowPageMessage(ui_->message, text, error);
}

QString HullClickPage::message() const { return ui_->message->text(); }

QTableWidget* HullClickPage::table() const { return ui_->table; }

ClickImageView* HullClickPage::image_view() const { return ui_->image; }

bool HullClickPage::isComplete() const { return state_->PlacedIn(side_) >= kMinPoints; }

}  // namespace lookout::gui
