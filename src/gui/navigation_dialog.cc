#include "gui/navigation_dialog.h"

#include "core/bridge/nav_input.h"
#include "core/pipeline/bridge_link.h"
#include "core/pipeline/nav_feed.h"
#include "gui/display_format.h"

#include <exception>
#include <string>
#include <vector>

#include "ui_navigation_dialog.h"
#include <QDialogButtonBox>
#include <QPushButton>
#include <QSettings>

namespace lookout::gui {
namespace {

constexpr const char* kInputsKey = "navigation/inputs";
constexpr const char* kOutputKey = "navigation/output";
constexpr int kPollMs = 500;

}  // namespace

NavigationSettings NavigationSettings::Load() {
  QSettings settings;
  NavigationSettings s;
  s.inputs = settings.value(kInputsKey).toStringList();
  s.output = settings.value(kOutputKey).toString();
  return s;
}

void NavigationSettings::Save() const {
  QSettings settings;
  settings.setValue(kInputsKey, inputs);
  settings.setValue(kOutputKey, output);
}

NavigationDialog::NavigationDialog(QWidget* parent)
    : QDialog(parent), ui_(std::make_unique<Ui::NavigationDialog>()) {
  ui_->setupUi(this);
  connect(ui_->test, &QPushButton::clicked, this, &NavigationDialog::Test);
  connect(ui_->buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(ui_->buttons, &QDialogButtonBox::accepted, this, [this] {
    const NavigationSettings s = settings();
    s.Save();
    emit Accepted(s);
    accept();
  });
  poll_.setInterval(kPollMs);
  connect(&poll_, &QTimer::timeout, this, &NavigationDialog::ShowTest);
  SetSettings(NavigationSettings::Load());
}

NavigationDialog::~NavigationDialog() = default;

void NavigationDialog::SetSettings(const NavigationSettings& settings) {
  ui_->inputs->setPlainText(settings.inputs.join(QLatin1Char('\n')));
  ui_->output->setText(settings.output);
}

NavigationSettings NavigationDialog::settings() const {
  NavigationSettings s;
  for (const QString& line : ui_->inputs->toPlainText().split(QLatin1Char('\n'))) {
    if (!line.trimmed().isEmpty()) s.inputs << line.trimmed();
  }
  s.output = ui_->output->text().trimmed();
  return s;
}

void NavigationDialog::SetSessionStatus(const QString& text) {
  ui_->status->setText(text.isEmpty() ? tr("No session is running.") : text);
}

void NavigationDialog::Test() {
  test_inputs_.reset();  // the last test's threads end first
  poll_.stop();
  std::vector<std::string> urls;
  for (const QString& url : settings().inputs) urls.push_back(url.toStdString());
  if (urls.empty()) {
    ui_->test_status->setText(tr("No inputs to test."));
    return;
  }
  try {
    test_feed_ = std::make_shared<NavFeed>();
    test_inputs_ = std::make_unique<BridgeInputs>(urls, test_feed_);
  } catch (const std::exception& e) {
    ui_->test_status->setText(QString::fromStdString(e.what()));
    return;
  }
  poll_.start();
  ShowTest();
}

void NavigationDialog::ShowTest() {
  if (!test_inputs_) return;
  OwnShipInput own;
  test_feed_->AddNavigation(SteadyNowS(), &own);
  ui_->test_status->setText(QString::fromStdString(test_inputs_->StatusLine()) + QLatin1Char('\n') +
                            OwnShipText(own));
}

QString NavigationDialog::test_text() const { return ui_->test_status->text(); }

}  // namespace lookout::gui
