#pragma once

#include "core/pipeline/pipeline.h"
#include "core/util/parameters.h"

#include <functional>
#include <memory>
#include <vector>

#include <QString>
#include <QStringList>
#include <QWidget>

class QLabel;

namespace lookout::gui {

// The Options panel (a dock): an editor per parameter of the measurement's, the tracker's,
// own-ship motion's, the alerts' and the AIS fusion's tables (MeasurementParameters(),
// TrackerParameters(), MotionParameters(), AlertParameters(), FusionParameters(); GUIDE §2), its
// range, unit and description from the table.
// Edits take effect only on Apply, which validates them and emits Applied() with a new immutable
// PipelineOptions for the worker to swap in (GUIDE §3). Options files are those of
// LoadPipelineOptions().
class OptionsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit OptionsPanel(QWidget* parent = nullptr);

  // The options last applied: the defaults until Apply().
  std::shared_ptr<const PipelineOptions> applied() const { return applied_; }
  // The editor of a dotted key with its section, "tracking.confirm_hits": a QDoubleSpinBox,
  // QSpinBox, QCheckBox or QComboBox; null for an unknown key.
  QWidget* editor(const QString& key) const {
    for (const Row& row : rows_) {
      if (row.key == key) return row.editor;
    }
    return nullptr;
  }
  // Every key shown, in table order.
  QStringList keys() const {
    QStringList keys;
    for (const Row& row : rows_) keys << row.key;
    return keys;
  }
  // The last message (an error names the key, or the file and key), empty after success.
  QString message() const;

 public slots:
  // Validates the editors; when they are good they become applied() and Applied() follows,
  // else the message names the bad key and applied() stays. Returns true on success.
  bool Apply();
  // The editors show the defaults (Apply to use them).
  void ResetToDefaults();
  // The editors' values (validated as by Apply) into an options file; false and a message
  // naming the file when it cannot be written.
  bool SaveTo(const QString& path);
  // The editors show an options file's values (Apply to use them); false and the loader's
  // message (naming the file and key) when it does not load, the editors unchanged.
  bool LoadFrom(const QString& path);

 signals:
  void Applied(std::shared_ptr<const lookout::PipelineOptions> options);

 private:
  struct Row {
    QString key;  // with its section
    ParameterInfo info;
    std::function<double(const PipelineOptions&)> get;
    std::function<void(PipelineOptions&, double)> set;
    QWidget* editor = nullptr;
  };
  template <typename O>
  QWidget* AddGroup(const QString& title, const QString& section, const ParameterTable<O>& table,
                    O PipelineOptions::*member);
  QWidget* MakeEditor(const Row& row);
  void Show(const PipelineOptions& options);
  // The editors' values; empty error when all are good.
  PipelineOptions Collect(QString* error) const;
  void SetMessage(const QString& text, bool error);

  std::vector<Row> rows_;
  std::shared_ptr<const PipelineOptions> applied_;
  QLabel* message_ = nullptr;
};

}  // namespace lookout::gui

Q_DECLARE_METATYPE(std::shared_ptr<const lookout::PipelineOptions>)
