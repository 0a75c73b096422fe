#include "gui/alert_sound.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <QFile>
#include <QSoundEffect>
#include <QUrl>
#include <QtGlobal>
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
#include <QMediaDevices>
#else
#include <QAudioDeviceInfo>
#endif

namespace lookout::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFadeS = 0.006;
// The tones are ready this soon on a working output.
constexpr int kReadyTimeoutMs = 5000;

void PutLe(QByteArray* out, uint32_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out->append(static_cast<char>((value >> (8 * i)) & 0xff));
}

// A default audio output exists. Without a sound server Qt 5's PulseAudio plugin lists one
// nameless device yet has no default: that is none.
bool HasAudioOutput() {
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  return !QMediaDevices::defaultAudioOutput().isNull();
#else
  const QAudioDeviceInfo device = QAudioDeviceInfo::defaultOutputDevice();
  return !device.isNull() && !device.deviceName().isEmpty();
#endif
}

}  // namespace

QByteArray MakeBeepWav(double tone_hz, int beeps, double beep_s, double gap_s, double period_s,
                       int sample_rate_hz) {
  const double sound_s = beeps * beep_s + std::max(0, beeps - 1) * gap_s;
  const int samples = static_cast<int>(std::lround(std::max(period_s, sound_s) * sample_rate_hz));
  QByteArray pcm;
  pcm.reserve(samples * 2);
  constexpr double kAmplitude = 0.6 * 32767.0;
  for (int i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / sample_rate_hz;
    const int beep = static_cast<int>(t / (beep_s + gap_s));
    const double in_beep = t - beep * (beep_s + gap_s);
    double value = 0.0;
    if (beep < beeps && in_beep < beep_s) {
      const double fade = std::min({1.0, in_beep / kFadeS, (beep_s - in_beep) / kFadeS});
      value = kAmplitude * fade * std::sin(2.0 * kPi * tone_hz * t);
    }
    PutLe(&pcm, static_cast<uint16_t>(static_cast<int16_t>(std::lround(value))), 2);
  }
  QByteArray wav("RIFF");
  PutLe(&wav, static_cast<uint32_t>(36 + pcm.size()), 4);
  wav.append("WAVEfmt ");
  PutLe(&wav, 16, 4);                                         // fmt chunk size
  PutLe(&wav, 1, 2);                                          // PCM
  PutLe(&wav, 1, 2);                                          // mono
  PutLe(&wav, static_cast<uint32_t>(sample_rate_hz), 4);      // sample rate
  PutLe(&wav, static_cast<uint32_t>(sample_rate_hz * 2), 4);  // byte rate
  PutLe(&wav, 2, 2);                                          // block align
  PutLe(&wav, 16, 2);                                         // bits per sample
  wav.append("data");
  PutLe(&wav, static_cast<uint32_t>(pcm.size()), 4);
  wav.append(pcm);
  return wav;
}

AlertSound::AlertSound(QObject* parent) : QObject(parent) {
  warning_repeat_.setInterval(kWarningRepeatMs);
  connect(&warning_repeat_, &QTimer::timeout, this, [this] {
    if (warning_) warning_->play();
  });
  if (!HasAudioOutput()) {
    off_reason_ = tr("no audio output device");
    return;
  }
  if (!dir_.isValid()) {
    off_reason_ = tr("cannot write the alert tones: %1").arg(dir_.errorString());
    return;
  }
  // Alarm: three beeps at 880 Hz each second, looped while it sounds. Warning: two at 660 Hz.
  alarm_ = Load(QStringLiteral("alarm.wav"), MakeBeepWav(880.0, 3, 0.15, 0.1, 1.0));
  warning_ = Load(QStringLiteral("warning.wav"), MakeBeepWav(660.0, 2, 0.12, 0.1, 0.5));
  if (alarm_) alarm_->setLoopCount(QSoundEffect::Infinite);
  // An output that never gets the tones ready plays nothing, silently: say so instead.
  QTimer::singleShot(kReadyTimeoutMs, this, [this] {
    for (const QSoundEffect* effect : {alarm_, warning_}) {
      if (effect && effect->status() != QSoundEffect::Ready) {
        TurnOff(tr("the audio output does not answer"));
        return;
      }
    }
  });
}

AlertSound::~AlertSound() = default;

QSoundEffect* AlertSound::Load(const QString& name, const QByteArray& wav) {
  if (!available()) return nullptr;
  const QString path = dir_.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(wav) != wav.size()) {
    TurnOff(tr("cannot write %1: %2").arg(path, file.errorString()));
    return nullptr;
  }
  file.close();
  auto* effect = new QSoundEffect(this);
  connect(effect, &QSoundEffect::statusChanged, this, [this, effect] {
    if (effect->status() == QSoundEffect::Error) TurnOff(tr("the audio output does not play"));
  });
  effect->setSource(QUrl::fromLocalFile(path));
  effect->setVolume(0.8);
  return effect;
}

void AlertSound::TurnOff(const QString& reason) {
  if (!available()) return;
  off_reason_ = reason;
  warning_repeat_.stop();
  if (alarm_) alarm_->stop();
  if (warning_) warning_->stop();
  emit Unavailable(reason);
}

void AlertSound::SetSounding(std::optional<AlertPriority> priority) {
  if (priority == AlertPriority::kCaution) priority.reset();  // cautions never sound
  if (priority == sounding_) return;
  sounding_ = priority;
  if (!available()) return;
  const bool alarm = sounding_ == AlertPriority::kAlarm;
  const bool warning = sounding_ == AlertPriority::kWarning;
  if (alarm_) {
    if (alarm && !alarm_->isPlaying()) alarm_->play();
    if (!alarm) alarm_->stop();
  }
  if (warning) {
    if (warning_) warning_->play();
    warning_repeat_.start();
  } else {
    warning_repeat_.stop();
  }
}

}  // namespace lookout::gui
