#include "core/live/gst_grabber.h"

#include "core/util/check.h"

#include <chrono>
#include <cmath>
#include <mutex>

#include <gst/app/gstappsink.h>
#include <gst/gst.h>
#include <gst/video/video.h>

namespace lookout {
namespace {

using Clock = std::chrono::steady_clock;
constexpr GstClockTime kPollNs = 100 * GST_MSECOND;  // how often the bus is looked at

void InitGstreamerOnce() {
  static std::once_flag once;
  std::call_once(once, [] { gst_init(nullptr, nullptr); });
}

// The first appsink of the pipeline, with a reference, or null.
GstElement* FindAppSink(GstElement* pipeline) {
  if (GST_IS_APP_SINK(pipeline)) return GST_ELEMENT(gst_object_ref(pipeline));
  if (!GST_IS_BIN(pipeline)) return nullptr;
  GstIterator* sinks = gst_bin_iterate_sinks(GST_BIN(pipeline));
  GValue item = G_VALUE_INIT;
  GstElement* found = nullptr;
  while (!found && gst_iterator_next(sinks, &item) == GST_ITERATOR_OK) {
    GstElement* element = GST_ELEMENT(g_value_get_object(&item));
    if (GST_IS_APP_SINK(element)) found = GST_ELEMENT(gst_object_ref(element));
    g_value_reset(&item);
  }
  g_value_unset(&item);
  gst_iterator_free(sinks);
  return found;
}

class GstGrabber : public FrameGrabber {
 public:
  GstGrabber(const std::string& pipeline_text, const std::string& spec,
             const GrabberOptions& options)
      : spec_(spec), stall_timeout_s_(options.stall_timeout_s) {
    InitGstreamerOnce();
    GError* error = nullptr;
    pipeline_ = gst_parse_launch(pipeline_text.c_str(), &error);
    if (error != nullptr) {
      const std::string message = error->message;
      g_error_free(error);
      Release();
      throw Error("camera '" + spec_ + "': the GStreamer pipeline does not parse: " + message);
    }
    sink_ = FindAppSink(pipeline_);
    if (sink_ == nullptr) {
      Release();
      throw Error("camera '" + spec_ + "': the GStreamer pipeline has no appsink");
    }
    bus_ = gst_element_get_bus(pipeline_);
    if (gst_element_set_state(pipeline_, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE) {
      const std::string message = BusFailure();
      Release();
      throw Error("camera '" + spec_ + "': the GStreamer pipeline does not start" +
                  (message.empty() ? std::string() : ": " + message));
    }
    // The first image proves the stream works; connecting can take longer than a stall.
    first_ = PullSample(std::max(options.open_timeout_s, stall_timeout_s_));
    if (first_ == nullptr) {
      const std::string message = last_error_;
      Release();
      throw Error("camera '" + spec_ + "': no stream (" + message + ")");
    }
  }

  ~GstGrabber() override { Release(); }

  bool Grab(cv::Mat* bgr) override {
    GstSample* sample = first_ != nullptr ? first_ : PullSample(stall_timeout_s_);
    first_ = nullptr;
    if (sample == nullptr) return false;
    const bool converted = ToMat(sample, bgr);
    capture_time_ = SampleClockTime(sample);
    gst_sample_unref(sample);
    return converted;
  }

  std::string LastError() const override { return last_error_; }
  std::optional<Clock::time_point> CaptureTime() const override { return capture_time_; }

 private:
  // The next image, or null with last_error_ set: an error or end-of-stream on the bus, or
  // no image for `timeout_s`.
  GstSample* PullSample(double timeout_s) {
    const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                          std::chrono::duration<double>(timeout_s));
    while (true) {
      GstSample* sample = gst_app_sink_try_pull_sample(GST_APP_SINK(sink_), kPollNs);
      if (sample != nullptr) return sample;
      const std::string failure = BusFailure();
      if (!failure.empty()) {
        last_error_ = failure;
        return nullptr;
      }
      if (gst_app_sink_is_eos(GST_APP_SINK(sink_))) {
        last_error_ = "the stream ended";
        return nullptr;
      }
      if (Clock::now() > deadline) {
        last_error_ =
            "no image for " + std::to_string(static_cast<int>(std::lround(timeout_s))) + " s";
        return nullptr;
      }
    }
  }

  // The first error or end-of-stream waiting on the bus, as text; empty when there is none.
  std::string BusFailure() {
    if (bus_ == nullptr) return {};
    GstMessage* message = gst_bus_pop_filtered(
        bus_, static_cast<GstMessageType>(GST_MESSAGE_ERROR | GST_MESSAGE_EOS));
    if (message == nullptr) return {};
    std::string text = "the stream ended";
    if (GST_MESSAGE_TYPE(message) == GST_MESSAGE_ERROR) {
      GError* error = nullptr;
      gchar* debug = nullptr;
      gst_message_parse_error(message, &error, &debug);
      text = error != nullptr ? error->message : "GStreamer error";
      if (error != nullptr) g_error_free(error);
      g_free(debug);
    }
    gst_message_unref(message);
    return text;
  }

  // The sample's timestamp on the pipeline clock (base time + running time). GStreamer's
  // system clock is CLOCK_MONOTONIC, which is what steady_clock reads on Linux; any other
  // clock, or a time that is not plausible, gives nullopt (stamped on arrival instead).
  std::optional<Clock::time_point> SampleClockTime(GstSample* sample) const {
    GstBuffer* buffer = gst_sample_get_buffer(sample);
    const GstSegment* segment = gst_sample_get_segment(sample);
    if (buffer == nullptr || segment == nullptr || !GST_BUFFER_PTS_IS_VALID(buffer))
      return std::nullopt;
    GstClock* clock = gst_element_get_clock(pipeline_);
    if (clock == nullptr) return std::nullopt;
    GstClockType type = GST_CLOCK_TYPE_REALTIME;
    if (GST_IS_SYSTEM_CLOCK(clock)) g_object_get(clock, "clock-type", &type, nullptr);
    gst_object_unref(clock);
    if (type != GST_CLOCK_TYPE_MONOTONIC) return std::nullopt;
    const guint64 running =
        gst_segment_to_running_time(segment, GST_FORMAT_TIME, GST_BUFFER_PTS(buffer));
    if (running == GST_CLOCK_TIME_NONE) return std::nullopt;
    const Clock::time_point at(std::chrono::duration_cast<Clock::duration>(
        std::chrono::nanoseconds(gst_element_get_base_time(pipeline_) + running)));
    const auto age = Clock::now() - at;
    if (age < -std::chrono::milliseconds(50) || age > std::chrono::seconds(5)) return std::nullopt;
    return at;
  }

  bool ToMat(GstSample* sample, cv::Mat* bgr) {
    GstVideoInfo info;
    GstCaps* caps = gst_sample_get_caps(sample);
    GstBuffer* buffer = gst_sample_get_buffer(sample);
    if (caps == nullptr || buffer == nullptr || !gst_video_info_from_caps(&info, caps) ||
        GST_VIDEO_INFO_FORMAT(&info) != GST_VIDEO_FORMAT_BGR) {
      last_error_ = "the pipeline delivers something other than BGR images";
      return false;
    }
    GstMapInfo map;
    if (!gst_buffer_map(buffer, &map, GST_MAP_READ)) {
      last_error_ = "an image buffer could not be read";
      return false;
    }
    const cv::Mat view(GST_VIDEO_INFO_HEIGHT(&info), GST_VIDEO_INFO_WIDTH(&info), CV_8UC3, map.data,
                       static_cast<size_t>(GST_VIDEO_INFO_PLANE_STRIDE(&info, 0)));
    view.copyTo(*bgr);
    gst_buffer_unmap(buffer, &map);
    return true;
  }

  void Release() {
    if (first_ != nullptr) gst_sample_unref(first_);
    first_ = nullptr;
    if (pipeline_ != nullptr) gst_element_set_state(pipeline_, GST_STATE_NULL);
    if (bus_ != nullptr) gst_object_unref(bus_);
    if (sink_ != nullptr) gst_object_unref(sink_);
    if (pipeline_ != nullptr) gst_object_unref(pipeline_);
    bus_ = nullptr;
    sink_ = nullptr;
    pipeline_ = nullptr;
  }

  std::string spec_;
  double stall_timeout_s_;
  GstElement* pipeline_ = nullptr;
  GstElement* sink_ = nullptr;
  GstBus* bus_ = nullptr;
  GstSample* first_ = nullptr;  // pulled by the constructor, handed out by the first Grab()
  std::string last_error_;
  std::optional<Clock::time_point> capture_time_;
};

}  // namespace

std::unique_ptr<FrameGrabber> OpenGstGrabber(const std::string& pipeline,
                                             const std::string& spec_text,
                                             const GrabberOptions& options) {
  return std::make_unique<GstGrabber>(pipeline, spec_text, options);
}

}  // namespace lookout
