#pragma once

#include "core/alert/alert.h"

#include <optional>

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <QTimer>

class QSoundEffect;

namespace lookout::gui {

// A tone pattern as a 16-bit mono PCM WAV file: `beeps` beeps of `tone_hz`, each `beep_s`
// long with `gap_s` between them, then silence up to `period_s`; each beep fades in and out
// over a few milliseconds so it does not click.
QByteArray MakeBeepWav(double tone_hz, int beeps, double beep_s, double gap_s, double period_s,
                       int sample_rate_hz = 44100);

// The alert sounds (issue 19) through Qt Multimedia: an alarm is three short high beeps
// repeated every second for as long as an alarm sounds; a warning a short double beep,
// repeated every kWarningRepeatMs; cautions never sound (IEC 62923-1). The tones are
// generated into a temporary folder when the object is made. Without an audio output device
// (Xvfb, a bridge PC without a sound card) or when the output fails, the alerts stay visual
// and off_reason() says why.
class AlertSound : public QObject {
  Q_OBJECT

 public:
  static constexpr int kWarningRepeatMs = 10000;

  explicit AlertSound(QObject* parent = nullptr);
  ~AlertSound() override;

  // What sounds: the highest priority sounding (FrameResult::sounding), nullopt for silence.
  void SetSounding(std::optional<AlertPriority> priority);
  std::optional<AlertPriority> sounding() const { return sounding_; }
  bool available() const { return off_reason_.isEmpty(); }
  // Empty while sound works; else why it is off.
  QString off_reason() const { return off_reason_; }

 signals:
  // Sound went off (or could not start): the status bar says so.
  void Unavailable(const QString& reason);

 private:
  void TurnOff(const QString& reason);
  QSoundEffect* Load(const QString& name, const QByteArray& wav);

  QTemporaryDir dir_;
  QSoundEffect* alarm_ = nullptr;
  QSoundEffect* warning_ = nullptr;
  QTimer warning_repeat_;
  std::optional<AlertPriority> sounding_;
  QString off_reason_;
};

}  // namespace lookout::gui
