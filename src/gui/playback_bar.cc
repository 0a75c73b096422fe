#include "gui/playback_bar.h"

#include "gui/display_format.h"
#include "gui/media_icons.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>

namespace lookout::gui {
namespace {

constexpr double kRates[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};

}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  const auto make_button = [this](const QString& tip) {
    auto* button = new QToolButton(this);
    button->setToolTip(tip);
    button->setFocusPolicy(Qt::NoFocus);  // Space and arrows belong to the window shortcuts
    button->setAutoRaise(true);
    button->setIconSize(QSize(24, 24));
    return button;
  };
  step_back_ = make_button(tr("Step backward (Left)"));
  play_ = make_button(tr("Play (Space)"));
  step_ = make_button(tr("Step forward (Right)"));
  loop_ = make_button(tr("Loop: start over at the end"));
  loop_->setCheckable(true);
  connect(step_back_, &QToolButton::clicked, this, [this] { emit StepClicked(-1); });
  connect(play_, &QToolButton::clicked, this, &PlaybackBar::PlayPauseClicked);
  connect(step_, &QToolButton::clicked, this, [this] { emit StepClicked(1); });
  connect(loop_, &QToolButton::toggled, this, &PlaybackBar::LoopChanged);

  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setFocusPolicy(Qt::NoFocus);
  slider_->setRange(0, 0);
  slider_->setMinimumWidth(160);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) { emit SeekRequested(value); });

  position_ = new QLabel(this);
  position_->setMinimumWidth(position_->fontMetrics().horizontalAdvance(
      QStringLiteral("Frame 0000/0000   00:00.0 / 00:00.0")));
  position_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  rate_ = new QComboBox(this);
  rate_->setFocusPolicy(Qt::NoFocus);
  rate_->setToolTip(tr("Playback rate"));
  for (const double rate : kRates) rate_->addItem(QStringLiteral("%1×").arg(rate), rate);
  rate_->setCurrentIndex(2);
  connect(rate_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int) { emit RateChanged(rate()); });

  layout->addWidget(step_back_);
  layout->addWidget(play_);
  layout->addWidget(step_);
  layout->addWidget(slider_, 1);
  layout->addWidget(position_);
  layout->addWidget(rate_);
  layout->addWidget(loop_);
  UpdateIcons();
  SetRecording(0, 0.0);
}

void PlaybackBar::SetRecording(qint64 frame_count, double duration_s) {
  frame_count_ = frame_count;
  duration_s_ = duration_s;
  index_ = -1;
  time_s_ = 0.0;
  for (QWidget* w : std::initializer_list<QWidget*>{step_back_, play_, step_, slider_}) {
    w->setEnabled(frame_count > 0);
  }
  const QSignalBlocker blocker(slider_);  // not a seek request
  slider_->setRange(0, static_cast<int>(std::clamp<qint64>(frame_count - 1, 0, INT_MAX)));
  slider_->setValue(0);
  UpdateLabel();
}

void PlaybackBar::SetPosition(qint64 index, double time_s) {
  index_ = index;
  time_s_ = time_s;
  if (!slider_->isSliderDown()) {  // the officer is dragging: leave the knob to him
    const QSignalBlocker blocker(slider_);
    slider_->setValue(static_cast<int>(std::clamp<qint64>(index, 0, INT_MAX)));
  }
  UpdateLabel();
}

void PlaybackBar::SetPlaying(bool playing) {
  playing_ = playing;
  UpdateIcons();
}

void PlaybackBar::SetRate(double rate) {
  const int index = rate_->findData(rate);
  if (index >= 0) rate_->setCurrentIndex(index);
}

void PlaybackBar::SetLoop(bool loop) { loop_->setChecked(loop); }

double PlaybackBar::rate() const { return rate_->currentData().toDouble(); }

bool PlaybackBar::loop() const { return loop_->isChecked(); }

void PlaybackBar::UpdateIcons() {
  const QColor color = palette().color(QPalette::ButtonText);
  play_->setIcon(MediaIcon(playing_ ? MediaGlyph::kPause : MediaGlyph::kPlay, color));
  play_->setToolTip(playing_ ? tr("Pause (Space)") : tr("Play (Space)"));
  step_->setIcon(MediaIcon(MediaGlyph::kStepForward, color));
  step_back_->setIcon(MediaIcon(MediaGlyph::kStepBackward, color));
  loop_->setIcon(MediaIcon(MediaGlyph::kLoop, color));
}

void PlaybackBar::UpdateLabel() {
  // Frames are numbered from 1 on screen (the files number them from 0).
  const QString frame = index_ >= 0 ? tr("Frame %1/%2").arg(index_ + 1).arg(frame_count_)
                                    : tr("Frame –/%1").arg(frame_count_);
  position_->setText(
      QStringLiteral("%1   %2 / %3").arg(frame, FormatTime(time_s_), FormatTime(duration_s_)));
}

void PlaybackBar::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange && play_) UpdateIcons();
}

}  // namespace lookout::gui
