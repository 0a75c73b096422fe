#pragma once

#include <memory>

#include <QDialog>
#include <QString>
#include <QStringList>
#include <QTimer>

namespace Ui {
class NavigationDialog;
}

namespace lookout {
class BridgeInputs;
class NavFeed;
}  // namespace lookout

namespace lookout::gui {

// The bridge network the GUI uses (issue 18), kept in QSettings: navigation inputs for live
// cameras, the output of targets and alerts for every session.
struct NavigationSettings {
  QStringList inputs;  // endpoint URLs (core/bridge/endpoint.h)
  QString output;      // an output URL or a file; empty: none
  static NavigationSettings Load();
  void Save() const;
};

// Tools ▸ Navigation and bridge network…: the inputs (one URL per line) with a Test that opens
// them for a look (each input's status and the own ship decoded so far), the output, and the
// running session's status. OK saves and emits Accepted().
class NavigationDialog : public QDialog {
  Q_OBJECT

 public:
  explicit NavigationDialog(QWidget* parent = nullptr);
  ~NavigationDialog() override;  // a running test's inputs stop (their threads join quickly)

  void SetSettings(const NavigationSettings& settings);
  NavigationSettings settings() const;
  // The session's status (inputs and output) under the fields.
  void SetSessionStatus(const QString& text);
  // The Test button: opens the listed inputs until the dialog closes or Test is pressed again.
  void Test();
  QString test_text() const;

 signals:
  void Accepted(const lookout::gui::NavigationSettings& settings);

 private:
  void ShowTest();

  std::unique_ptr<Ui::NavigationDialog> ui_;
  std::shared_ptr<NavFeed> test_feed_;
  std::unique_ptr<BridgeInputs> test_inputs_;
  QTimer poll_;
};

}  // namespace lookout::gui
