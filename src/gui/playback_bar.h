#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace lookout::gui {

// Playback controls under the video: step back, play/pause, step forward, a seek slider with
// the time, the rate (0.25x to 8x) and loop. It only shows state and asks; the playback
// thread does the work.
class PlaybackBar : public QWidget {
  Q_OBJECT

 public:
  explicit PlaybackBar(QWidget* parent = nullptr);

  // A recording of `frame_count` frames lasting `duration_s` (0 frames: all disabled).
  void SetRecording(qint64 frame_count, double duration_s);
  void SetPosition(qint64 index, double time_s);
  void SetPlaying(bool playing);
  void SetRate(double rate);
  void SetLoop(bool loop);
  double rate() const;
  bool loop() const;

 signals:
  void PlayPauseClicked();
  void StepClicked(int delta);
  void SeekRequested(qint64 index);
  void RateChanged(double rate);
  void LoopChanged(bool loop);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void UpdateIcons();
  void UpdateLabel();

  QToolButton* step_back_ = nullptr;
  QToolButton* play_ = nullptr;
  QToolButton* step_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* position_ = nullptr;
  QComboBox* rate_ = nullptr;
  QToolButton* loop_ = nullptr;
  qint64 frame_count_ = 0;
  double duration_s_ = 0.0;
  qint64 index_ = -1;
  double time_s_ = 0.0;
  bool playing_ = false;
};

}  // namespace lookout::gui
