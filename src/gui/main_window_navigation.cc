// MainWindow and the bridge network (issue 18): the navigation dialog, each session's NMEA
// output, the live cameras' navigation inputs.
#include "gui/live_session.h"
#include "gui/main_window.h"

#include <QStatusBar>

namespace lookout::gui {

QWidget* MainWindow::OpenNavigationDialog() {
  auto* dialog = new NavigationDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->SetSettings(navigation_);
  dialog->SetSessionStatus(NavigationStatus());
  connect(dialog, &NavigationDialog::Accepted, this, &MainWindow::ApplyNavigation);
  dialog->show();
  return dialog;
}

void MainWindow::ApplyNavigation(const NavigationSettings& settings) {
  const bool inputs_changed = settings.inputs != navigation_.inputs;
  navigation_ = settings;
  if (current_) StartNmeaOutput(current_);
  LiveSession* cameras = live();
  if (cameras && inputs_changed) {
    LiveConnection again = cameras->connection();
    again.nav_inputs = navigation_.inputs;
    ConnectLive(again);
  }
}

void MainWindow::StartNmeaOutput(AnalysisSession* session) {
  const QString error = session->SetNmeaOutput(navigation_.output);
  if (!error.isEmpty()) ReportError(error);
}

QString MainWindow::NavigationStatus() const {
  QStringList lines;
  if (const LiveSession* cameras = live()) {
    const QString inputs = cameras->nav_status();
    lines << (inputs.isEmpty() ? tr("No navigation inputs: own ship unknown, motion relative.")
                               : inputs);
  } else if (current_) {
    lines << tr("A recording: own ship from its nav.nmea (inputs are used with live cameras).");
  }
  if (current_) {
    const QString output = current_->nmea_output_summary();
    lines << (output.isEmpty() ? tr("No NMEA output.") : output);
  }
  return lines.join(QLatin1Char('\n'));
}

}  // namespace lookout::gui
