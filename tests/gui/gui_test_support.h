#pragma once

// Shared by the GUI tests: the output folder for screenshots, small and damaged recordings,
// the demo rendered once for all runs, and a main() for QTest.

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"
#include "core/geometry/rig_io.h"
#include "core/io/recording.h"
#include "core/sim/scenario.h"
#include "core/sim/simulate.h"
#include "core/util/resources.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include <QApplication>
#include <QColor>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QString>
#include <QtTest>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace lookout::gui::testing {

// $LOOKOUT_TEST_OUTPUT (set by CTest), else a folder in the temp dir; created.
inline QString OutputDir() {
  const QByteArray env = qgetenv("LOOKOUT_TEST_OUTPUT");
  const QString dir = env.isEmpty() ? QDir::temp().filePath(QStringLiteral("lookout-test-output"))
                                    : QString::fromLocal8Bit(env);
  QDir().mkpath(dir);
  return dir;
}

// Sum of the absolute differences of red, green and blue: 0 for the same colour.
inline int ColorDistance(const QColor& a, const QColor& b) {
  return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
         std::abs(a.blue() - b.blue());
}

// The bundled demo scenario's first `frames` frames, rendered once into the output folder and
// reused by later runs (rendering takes tens of seconds; the scenario rarely changes).
inline QString DemoRecording(int frames) {
  const QString dir = QDir(OutputDir()).filePath(QStringLiteral("demo-%1").arg(frames));
  if (QFileInfo::exists(QDir(dir).filePath(QString::fromLatin1(recording_files::kInfo))))
    return dir;
  const QString partial = dir + QStringLiteral(".partial");
  QDir(partial).removeRecursively();
  SimulateOptions options;
  options.max_frames = frames;
  SimulateRecording(LoadScenario(ResourcePath("scenarios/demo.yaml")), partial.toStdString(),
                    options);
  QDir(dir).removeRecursively();
  QDir().rename(partial, dir);
  return dir;
}

// A small recording of `frames` grey-and-colour frames (160x120 at 5 fps, noisy so the lossless
// videos are big enough for damage in their middle to hit frame data).
inline void WriteSmallRecording(const QString& dir, int frames) {
  constexpr int kWidthPx = 160, kHeightPx = 120;
  RecordingInfo info;
  info.source = "test:gui";
  info.fps = 5.0;
  info.width_px = kWidthPx;
  info.height_px = kHeightPx;
  const StereoRig rig = MakeStandardRig(2.0, 10.0, Intrinsics::FromHfov(kWidthPx, kHeightPx, 40.0));
  RecordingWriter writer(dir.toStdString(), info, RigToYaml(rig));
  for (int i = 0; i < frames; ++i) {
    StereoFrame frame;
    frame.left_time_s = frame.right_time_s = i / info.fps;
    frame.left = cv::Mat(kHeightPx, kWidthPx, CV_8UC3, cv::Scalar(30, 40, 200));
    cv::RNG rng(static_cast<uint64_t>(i) + 1);
    cv::Mat noise(kHeightPx, kWidthPx, CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 12);
    frame.left += noise;
    cv::rectangle(frame.left, cv::Rect(30 + 5 * i, 60, 8, 30), cv::Scalar::all(255), cv::FILLED);
    frame.right = frame.left.clone();
    writer.Write(frame);
  }
  writer.Close();
}

// A folder that looks like a recording, with garbage in every file.
inline void WriteCorruptRecording(const QString& dir) {
  QDir().mkpath(dir);
  const auto write = [&dir](const char* name, const std::string& text) {
    std::ofstream(QDir(dir).filePath(QString::fromLatin1(name)).toStdString(), std::ios::binary)
        << text;
  };
  write(recording_files::kInfo, "format_version: [not, a, number\n  fps: {{{\n");
  write(recording_files::kLeftVideo, std::string(4096, '\x5a'));
  write(recording_files::kRightVideo, std::string(4096, '\xa5'));
  write(recording_files::kFrames, "index,left_time_s,right_time_s\n0,zero,nil\n");
}

// A good small recording whose left video is overwritten in its middle: it opens, then a
// frame fails to decode.
inline void WriteDamagedRecording(const QString& dir) {
  WriteSmallRecording(dir, 12);
  QFile video(QDir(dir).filePath(QString::fromLatin1(recording_files::kLeftVideo)));
  if (!video.open(QIODevice::ReadWrite)) return;
  const qint64 size = video.size();
  video.seek(size * 2 / 5);
  video.write(QByteArray(static_cast<int>(size / 5), '\x55'));
}

// main() of a GUI test: QSettings kept away from the user's.
template <typename Test>
int RunGuiTest(int argc, char** argv) {
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("LookoutTest"));
  QCoreApplication::setApplicationName(QStringLiteral("lookout-gui-test"));
  QStandardPaths::setTestModeEnabled(true);
  Test test;
  return QTest::qExec(&test, argc, argv);
}

}  // namespace lookout::gui::testing
