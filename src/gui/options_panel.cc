#include "gui/options_panel.h"

#include "core/pipeline/options_io.h"
#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

namespace lookout::gui {
namespace {

// Fewest decimals (2 to 8) that show `value` exactly.
int DecimalsFor(double value) {
  for (int d = 2; d < 8; ++d) {
    const double scale = std::pow(10.0, d);
    if (std::fabs(std::round(value * scale) - value * scale) < 1e-6) return d;
  }
  return 8;
}

// What is typed in a spin box, without its suffix; the value it holds.
QString CleanText(const QAbstractSpinBox* spin) {
  if (const auto* d = qobject_cast<const QDoubleSpinBox*>(spin)) return d->cleanText();
  return qobject_cast<const QSpinBox*>(spin)->cleanText();
}
double SpinValue(const QAbstractSpinBox* spin) {
  if (const auto* d = qobject_cast<const QDoubleSpinBox*>(spin)) return d->value();
  return qobject_cast<const QSpinBox*>(spin)->value();
}

// The description, then the key as files spell it with its range and unit.
QString Tooltip(const ParameterInfo& info) {
  QString text = QString::fromStdString(info.description + "\n" + info.key);
  if (info.kind == ParameterKind::kDouble || info.kind == ParameterKind::kInt)
    text += QStringLiteral(": %1 … %2 ").arg(info.min).arg(info.max) + info.unit.c_str();
  return text.trimmed();
}

}  // namespace

OptionsPanel::OptionsPanel(QWidget* parent)
    : QWidget(parent), applied_(std::make_shared<const PipelineOptions>()) {
  qRegisterMetaType<std::shared_ptr<const PipelineOptions>>();
  auto* content = new QWidget;
  auto* groups = new QVBoxLayout(content);
  groups->addWidget(AddGroup(tr("Measurement (top level)"), QString(), MeasurementParameters(),
                             &PipelineOptions::measurement));
  groups->addWidget(AddGroup(tr("Tracking (tracking:)"), QStringLiteral("tracking"),
                             TrackerParameters(), &PipelineOptions::tracking));
  groups->addWidget(AddGroup(tr("Own-ship motion (motion:)"), QStringLiteral("motion"),
                             MotionParameters(), &PipelineOptions::motion));
  groups->addWidget(AddGroup(tr("Alerts (alerts:)"), QStringLiteral("alerts"), AlertParameters(),
                             &PipelineOptions::alerts));
  groups->addWidget(AddGroup(tr("AIS fusion (fusion:)"), QStringLiteral("fusion"),
                             FusionParameters(), &PipelineOptions::fusion));
  groups->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* buttons = new QGridLayout;
  const auto button = [this, buttons](const QString& text, const QString& tip, int row, int column,
                                      std::function<void()> slot) {
    auto* b = new QPushButton(text);
    b->setToolTip(tip);
    connect(b, &QPushButton::clicked, this, std::move(slot));
    buttons->addWidget(b, row, column);
    return b;
  };
  const QString filter = tr("Options files (*.yaml *.yml);;All files (*)");
  const auto save = [this, filter] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save pipeline options"), {}, filter);
    if (!path.isEmpty()) SaveTo(path);
  };
  const auto load = [this, filter] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load pipeline options"), {}, filter);
    if (!path.isEmpty()) LoadFrom(path);
  };
  button(tr("&Apply"), tr("Check the values and use them from the next frame"), 0, 0, [this] {
    Apply();
  })->setObjectName(QStringLiteral("apply"));
  button(tr("Reset to &defaults"), tr("Show the defaults (Apply to use them)"), 0, 1,
         [this] { ResetToDefaults(); });
  button(tr("&Save…"), tr("Save these values as an options file"), 1, 0, save);
  button(tr("&Load…"), tr("Show an options file's values (Apply to use them)"), 1, 1, load);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(scroll, 1);
  layout->addWidget(message_);
  layout->addLayout(buttons);
  Show(*applied_);
}

template <typename O>
QWidget* OptionsPanel::AddGroup(const QString& title, const QString& section,
                                const ParameterTable<O>& table, O PipelineOptions::*member) {
  auto* box = new QGroupBox(title);
  auto* form = new QFormLayout(box);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  for (const auto& e : table.entries()) {
    Row row;
    const QString key = QString::fromStdString(e.info.key);
    row.key = section.isEmpty() ? key : section + QLatin1Char('.') + key;
    row.info = e.info;
    row.info.key = row.key.toStdString();  // messages name the key as files spell it
    row.get = [get = e.get, member](const PipelineOptions& p) { return get(p.*member); };
    row.set = [set = e.set, member](PipelineOptions& p, double v) { set(p.*member, v); };
    row.editor = MakeEditor(row);
    auto* label = new QLabel(QString::fromStdString(e.info.key));
    label->setToolTip(row.editor->toolTip());
    form->addRow(label, row.editor);
    rows_.push_back(std::move(row));
  }
  return box;
}

QWidget* OptionsPanel::MakeEditor(const Row& row) {
  const ParameterInfo& info = row.info;
  const QString unit = info.unit.empty() ? QString() : QString::fromStdString(" " + info.unit);
  QWidget* editor = nullptr;
  switch (info.kind) {
    case ParameterKind::kDouble: {
      auto* spin = new QDoubleSpinBox;
      spin->setDecimals(std::max(DecimalsFor(info.min), DecimalsFor(row.get(PipelineOptions{}))));
      spin->setRange(info.min, info.max);
      spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
      spin->setSuffix(unit);
      editor = spin;
      break;
    }
    case ParameterKind::kInt: {
      auto* spin = new QSpinBox;
      spin->setRange(static_cast<int>(info.min), static_cast<int>(info.max));
      spin->setSuffix(unit);
      editor = spin;
      break;
    }
    case ParameterKind::kBool:
      editor = new QCheckBox;
      break;
    case ParameterKind::kChoice: {
      auto* combo = new QComboBox;
      for (const std::string& name : info.choices) combo->addItem(QString::fromStdString(name));
      editor = combo;
      break;
    }
  }
  editor->setObjectName(row.key);
  editor->setToolTip(Tooltip(info));
  // Said while typing: out of range, the spin box would silently put the old value back.
  if (auto* spin = qobject_cast<QAbstractSpinBox*>(editor)) {
    connect(spin->findChild<QLineEdit*>(), &QLineEdit::textEdited, this, [this, spin, info] {
      bool ok = false;
      const double typed = spin->locale().toDouble(CleanText(spin), &ok);
      const std::string error = ok ? ParameterRangeError(info, typed) : std::string();
      SetMessage(QString::fromStdString(error), !error.empty());
    });
  }
  return editor;
}

QString OptionsPanel::message() const { return message_->text(); }
void OptionsPanel::SetMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold;") : QString());
}

void OptionsPanel::Show(const PipelineOptions& options) {
  for (const Row& row : rows_) {
    const double v = row.get(options);
    if (auto* spin = qobject_cast<QDoubleSpinBox*>(row.editor)) {
      spin->setDecimals(std::max(spin->decimals(), DecimalsFor(v)));
      spin->setRange(row.info.min, row.info.max);  // again, at that precision
      spin->setValue(v);
    } else if (auto* ispin = qobject_cast<QSpinBox*>(row.editor)) {
      ispin->setValue(static_cast<int>(v));
    } else if (auto* check = qobject_cast<QCheckBox*>(row.editor)) {
      check->setChecked(v != 0.0);
    } else if (auto* combo = qobject_cast<QComboBox*>(row.editor)) {
      combo->setCurrentIndex(static_cast<int>(v));
    }
  }
}

PipelineOptions OptionsPanel::Collect(QString* error) const {
  PipelineOptions options;
  error->clear();
  for (const Row& row : rows_) {
    double v = 0.0;
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(row.editor)) {
      // Out of range it is only typed, not taken: judge the text, not the old value.
      bool ok = spin->hasAcceptableInput();
      v = ok ? SpinValue(spin) : spin->locale().toDouble(CleanText(spin), &ok);
      const std::string range = ok ? ParameterRangeError(row.info, v) : std::string();
      if (!ok || !range.empty()) {
        *error = ok ? QString::fromStdString(range)
                    : tr("%1: '%2' is not a number").arg(row.key, CleanText(spin));
        return options;
      }
    } else if (auto* check = qobject_cast<QCheckBox*>(row.editor)) {
      v = check->isChecked() ? 1.0 : 0.0;
    } else if (auto* combo = qobject_cast<QComboBox*>(row.editor)) {
      v = combo->currentIndex();
    }
    row.set(options, v);
  }
  try {
    CheckParameters(MeasurementParameters(), options.measurement);
    CheckParameters(TrackerParameters(), options.tracking, "tracking.");
    options.Check();  // the rest, and what one field alone cannot tell
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
  }
  return options;
}

bool OptionsPanel::Apply() {
  QString error;
  const PipelineOptions options = Collect(&error);
  if (!error.isEmpty()) {
    SetMessage(tr("Not applied: %1").arg(error), true);
    return false;
  }
  applied_ = std::make_shared<const PipelineOptions>(options);
  SetMessage(tr("Applied from the next frame."), false);
  emit Applied(applied_);
  return true;
}

void OptionsPanel::ResetToDefaults() {
  Show(PipelineOptions{});
  SetMessage(tr("Defaults shown: Apply to use them."), false);
}

bool OptionsPanel::SaveTo(const QString& path) {
  QString error;
  const PipelineOptions options = Collect(&error);
  if (!error.isEmpty()) {
    SetMessage(tr("Not saved: %1").arg(error), true);
    return false;
  }
  std::vector<std::pair<std::string, std::string>> values;
  for (const Row& row : rows_) {
    values.emplace_back(row.key.toStdString(), FormatParameter(row.info, row.get(options)));
  }
  QFile file(path);
  const QByteArray text = QByteArray::fromStdString(
      "# Lookout pipeline options (LoadPipelineOptions, docs/ARCHITECTURE.md)\n" +
      NestYamlParameters(values));
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(text) != text.size()) {
    SetMessage(tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()),
               true);
    return false;
  }
  SetMessage(tr("Saved %1.").arg(QDir::toNativeSeparators(path)), false);
  return true;
}

bool OptionsPanel::LoadFrom(const QString& path) {
  PipelineOptions loaded;
  try {
    loaded = LoadPipelineOptions(path.toStdString());
  } catch (const std::exception& e) {
    SetMessage(tr("Not loaded: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  Show(loaded);
  SetMessage(tr("Loaded %1: Apply to use it.").arg(QDir::toNativeSeparators(path)), false);
  return true;
}

}  // namespace lookout::gui
