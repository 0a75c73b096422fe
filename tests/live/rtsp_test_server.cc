#include "live/rtsp_test_server.h"

#include "core/util/check.h"

#include <cmath>
#include <condition_variable>
#include <functional>
#include <future>
#include <initializer_list>
#include <map>
#include <mutex>
#include <thread>

#include "live/frame_code.h"
#include <gst/app/gstappsrc.h>
#include <gst/gst.h>
#include <gst/rtsp-server/rtsp-server.h>

namespace lookout::testing {
namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kKeptPushTimes = 10000;

const char* MountPath(Side side) { return side == Side::kLeft ? "/left" : "/right"; }

// OpenCV's GStreamer backend calls gst_init too; whichever runs first wins, and both are fine.
void InitGStreamerOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    GError* error = nullptr;
    if (!gst_init_check(nullptr, nullptr, &error)) {
      const std::string message = error ? error->message : "unknown error";
      g_clear_error(&error);
      throw Error("RtspTestServer: cannot initialise GStreamer: " + message);
    }
  });
}

// A missing plugin otherwise shows up only as a client that cannot connect; name the package.
void CheckElement(const char* name, const char* package) {
  GstElementFactory* factory = gst_element_factory_find(name);
  LOOKOUT_CHECK(factory != nullptr)
      << "RtspTestServer: GStreamer element " << name << " is missing; install " << package;
  gst_object_unref(factory);
}

// The encoder and payloader behind the appsrc; the payloader must be pay0 for the factory.
std::string EncoderLaunch(const std::string& codec, double fps) {
  if (codec == "h264") {
    CheckElement("x264enc", "gstreamer1.0-plugins-ugly");
    CheckElement("rtph264pay", "gstreamer1.0-plugins-good");
    // A key frame each second lets a client that joins the shared stream start quickly;
    // config-interval=-1 repeats SPS/PPS with every key frame for the same reason.
    const int key_int = std::max(1, static_cast<int>(std::lround(fps)));
    return "x264enc tune=zerolatency speed-preset=ultrafast key-int-max=" +
           std::to_string(key_int) + " ! rtph264pay name=pay0 pt=96 config-interval=-1";
  }
  if (codec == "mjpeg") {
    CheckElement("jpegenc", "gstreamer1.0-plugins-good");
    CheckElement("rtpjpegpay", "gstreamer1.0-plugins-good");
    return "jpegenc quality=85 ! rtpjpegpay name=pay0 pt=26";
  }
  throw Error("RtspTestServer: codec must be h264 or mjpeg, not '" + codec + "'");
}

}  // namespace

struct RtspTestServer::Impl {
  // One camera: its factory while mounted and the appsrc of its current shared media.
  struct Mount {
    Impl* impl = nullptr;
    Side side = Side::kLeft;
    const std::vector<cv::Mat>* frames = nullptr;
    GstRTSPMediaFactory* factory = nullptr;  // our ref; null while stopped
    GstRTSPMedia* media = nullptr;           // our ref to the newest media, live or not
    GstElement* appsrc = nullptr;            // our ref; null when no media is running
    bool media_gone = true;                  // `media` has been unprepared
    std::map<uint32_t, Clock::time_point> push_times;
  };

  explicit Impl(RtspTestServerOptions opts) : options(std::move(opts)) {
    LOOKOUT_CHECK(!options.left_frames.empty() && !options.right_frames.empty())
        << "RtspTestServer: each side needs at least one frame";
    LOOKOUT_CHECK(options.fps > 0.0 && options.fps <= 120.0)
        << "RtspTestServer: fps " << options.fps;
    LOOKOUT_CHECK(options.right_delay_s >= 0.0) << "RtspTestServer: right_delay_s must be >= 0";
    size = options.left_frames.front().size();
    for (const auto* frames : {&options.left_frames, &options.right_frames}) {
      for (const cv::Mat& f : *frames) {
        LOOKOUT_CHECK(f.type() == CV_8UC3 && f.size() == size)
            << "RtspTestServer: frames must all be BGR 8-bit of one size";
      }
    }
    LOOKOUT_CHECK(size.width >= 528 && size.height >= 48)
        << "RtspTestServer: frames too small for the frame code";
    mounts[0].side = Side::kLeft;
    mounts[0].frames = &options.left_frames;
    mounts[1].side = Side::kRight;
    mounts[1].frames = &options.right_frames;
    for (Mount& m : mounts) m.impl = this;
  }

  ~Impl() { Shutdown(); }

  void Start() {
    InitGStreamerOnce();
    CheckElement("appsrc", "gstreamer1.0-plugins-base");
    CheckElement("videoconvert", "gstreamer1.0-plugins-base");
    launch =
        "( appsrc name=src is-live=true format=time do-timestamp=true ! videoconvert ! "
        "video/x-raw,format=I420 ! " +
        EncoderLaunch(options.codec, options.fps) + " )";

    context = g_main_context_new();
    loop = g_main_loop_new(context, FALSE);
    server = gst_rtsp_server_new();
    gst_rtsp_server_set_address(server, "127.0.0.1");
    gst_rtsp_server_set_service(server, "0");  // any free port
    // Handle clients on our loop thread only, so mount changes there never race a request.
    GstRTSPThreadPool* pool = gst_rtsp_server_get_thread_pool(server);
    gst_rtsp_thread_pool_set_max_threads(pool, 0);
    g_object_unref(pool);
    mount_points = gst_rtsp_server_get_mount_points(server);
    for (Mount& m : mounts) MountOnLoop(m);

    GError* error = nullptr;
    server_source = gst_rtsp_server_create_source(server, nullptr, &error);
    if (server_source == nullptr) {
      const std::string message = error ? error->message : "unknown error";
      g_clear_error(&error);
      throw Error("RtspTestServer: cannot listen on 127.0.0.1: " + message);
    }
    g_source_attach(server_source, context);
    port = gst_rtsp_server_get_bound_port(server);
    // Sessions whose client vanished without a TEARDOWN expire as on a real camera.
    cleanup_source = g_timeout_source_new_seconds(1);
    g_source_set_callback(cleanup_source, &Impl::OnCleanupTimer, this, nullptr);
    g_source_attach(cleanup_source, context);

    loop_thread = std::thread([this] {
      g_main_context_push_thread_default(context);
      g_main_loop_run(loop);
      g_main_context_pop_thread_default(context);
    });
    start_time = Clock::now();
    feeder_thread = std::thread([this] { FeedLoop(); });
  }

  void Shutdown() {
    {
      std::lock_guard<std::mutex> lock(feeder_mutex);
      stopping = true;
    }
    feeder_wake.notify_all();
    if (feeder_thread.joinable()) feeder_thread.join();
    if (loop_thread.joinable()) {
      // Connected clients get an end of stream, not a hang.
      Stop({&mounts[0], &mounts[1]}, true);
      RunOnLoop([this] {
        gst_rtsp_server_client_filter(server, &Impl::CloseAnyClient, nullptr);
        g_source_destroy(server_source);  // stop listening
        g_source_destroy(cleanup_source);
      });
      g_main_loop_quit(loop);
      loop_thread.join();
      // Let the closed clients finish their teardown callbacks before the context goes.
      g_main_context_acquire(context);
      while (g_main_context_iteration(context, FALSE)) {
      }
      g_main_context_release(context);
    }
    WaitForMediaGone();
    for (Mount& m : mounts) {
      if (m.media != nullptr) {
        g_signal_handlers_disconnect_by_data(m.media, &m);
        g_object_unref(m.media);
      }
      if (m.appsrc != nullptr) gst_object_unref(m.appsrc);
      if (m.factory != nullptr) g_object_unref(m.factory);
      m = Mount{};
    }
    if (server_source != nullptr) g_source_unref(server_source);
    if (cleanup_source != nullptr) g_source_unref(cleanup_source);
    if (mount_points != nullptr) g_object_unref(mount_points);
    if (server != nullptr) g_object_unref(server);
    if (loop != nullptr) g_main_loop_unref(loop);
    if (context != nullptr) g_main_context_unref(context);
    server_source = cleanup_source = nullptr;
    mount_points = nullptr;
    server = nullptr;
    loop = nullptr;
    context = nullptr;
  }

  // Runs `fn` on the loop thread and waits for it: mount points, clients and sessions are only
  // ever changed there.
  void RunOnLoop(std::function<void()> fn) {
    struct Call {
      std::function<void()> fn;
      std::promise<void> done;
    };
    auto* call = new Call{std::move(fn), {}};
    std::future<void> done = call->done.get_future();
    g_main_context_invoke_full(
        context, G_PRIORITY_DEFAULT,
        [](gpointer data) -> gboolean {
          auto* c = static_cast<Call*>(data);
          c->fn();
          c->done.set_value();
          return G_SOURCE_REMOVE;
        },
        call, [](gpointer data) { delete static_cast<Call*>(data); });
    done.wait();
  }

  // --- mounts ---

  // Stops the mounts (StopMount); call from any thread but the loop's.
  void Stop(std::initializer_list<Mount*> stopping_mounts, bool end_stream) {
    bool ended = false;
    RunOnLoop([&] {
      for (Mount* m : stopping_mounts) ended |= UnmountOnLoop(*m, end_stream);
    });
    // Time for the EOS to pass the encoder and for the BYE to leave before the connections go;
    // rtpsession sends the BYE at once in a session this small.
    if (ended) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    RunOnLoop([&] {
      for (Mount* m : stopping_mounts) DisconnectOnLoop(*m);
    });
  }

  void MountOnLoop(Mount& m) {
    GstRTSPMediaFactory* factory = gst_rtsp_media_factory_new();
    gst_rtsp_media_factory_set_launch(factory, launch.c_str());
    // One media for all clients of a mount, as a camera has one sensor; a reconnecting client
    // joins the running stream.
    gst_rtsp_media_factory_set_shared(factory, TRUE);
    g_signal_connect(factory, "media-configure", G_CALLBACK(&Impl::OnMediaConfigure), &m);
    {
      std::lock_guard<std::mutex> lock(mutex);
      m.factory = factory;
    }
    gst_rtsp_mount_points_add_factory(mount_points, MountPath(m.side),
                                      GST_RTSP_MEDIA_FACTORY(g_object_ref(factory)));
  }

  // (loop thread) Takes the mount off the server: new DESCRIBEs get 404 Not Found and feeding
  // stops. With `end_stream`, the running media gets an EOS, on which its RTP session sends an RTCP
  // BYE to the clients. Returns whether an EOS was sent.
  bool UnmountOnLoop(Mount& m, bool end_stream) {
    GstRTSPMediaFactory* factory = nullptr;
    GstElement* appsrc = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex);
      std::swap(factory, m.factory);
      std::swap(appsrc, m.appsrc);
    }
    if (factory == nullptr) return false;  // already stopped
    gst_rtsp_mount_points_remove_factory(mount_points, MountPath(m.side));
    g_signal_handlers_disconnect_by_data(factory, &m);
    g_object_unref(factory);
    if (appsrc == nullptr) return false;
    if (end_stream) gst_app_src_end_of_stream(GST_APP_SRC(appsrc));
    gst_object_unref(appsrc);
    return end_stream;
  }

  // (loop thread) Drops the TCP connections of the mount's clients, then their sessions, which
  // tears the media down (a client over UDP keeps no other tie to the server).
  void DisconnectOnLoop(Mount& m) {
    const char* path = MountPath(m.side);
    gst_rtsp_server_client_filter(server, &Impl::CloseClientOfPath, const_cast<char*>(path));
    GstRTSPSessionPool* pool = gst_rtsp_server_get_session_pool(server);
    gst_rtsp_session_pool_filter(pool, &Impl::RemoveSessionOfPath, const_cast<char*>(path));
    g_object_unref(pool);
  }

  static bool SessionHasPath(GstRTSPSession* session, const char* path) {
    gint matched = 0;
    return gst_rtsp_session_get_media(session, path, &matched) != nullptr;
  }

  static GstRTSPFilterResult FindSessionOfPath(GstRTSPClient*, GstRTSPSession* session,
                                               gpointer data) {
    auto* query = static_cast<std::pair<const char*, bool>*>(data);
    if (SessionHasPath(session, query->first)) query->second = true;
    return GST_RTSP_FILTER_KEEP;
  }

  static GstRTSPFilterResult CloseClientOfPath(GstRTSPServer*, GstRTSPClient* client,
                                               gpointer path) {
    std::pair<const char*, bool> query(static_cast<const char*>(path), false);
    gst_rtsp_client_session_filter(client, &Impl::FindSessionOfPath, &query);
    return query.second ? GST_RTSP_FILTER_REMOVE : GST_RTSP_FILTER_KEEP;
  }

  static GstRTSPFilterResult CloseAnyClient(GstRTSPServer*, GstRTSPClient*, gpointer) {
    return GST_RTSP_FILTER_REMOVE;
  }

  static GstRTSPFilterResult RemoveSessionOfPath(GstRTSPSessionPool*, GstRTSPSession* session,
                                                 gpointer path) {
    return SessionHasPath(session, static_cast<const char*>(path)) ? GST_RTSP_FILTER_REMOVE
                                                                   : GST_RTSP_FILTER_KEEP;
  }

  static gboolean OnCleanupTimer(gpointer data) {
    auto* impl = static_cast<Impl*>(data);
    GstRTSPSessionPool* pool = gst_rtsp_server_get_session_pool(impl->server);
    gst_rtsp_session_pool_cleanup(pool);
    g_object_unref(pool);
    return G_SOURCE_CONTINUE;
  }

  // --- media (signals from the server's threads) ---

  static void OnMediaConfigure(GstRTSPMediaFactory*, GstRTSPMedia* media, gpointer data) {
    auto* m = static_cast<Mount*>(data);
    Impl* impl = m->impl;
    GstElement* bin = gst_rtsp_media_get_element(media);
    GstElement* appsrc = gst_bin_get_by_name_recurse_up(GST_BIN(bin), "src");
    gst_object_unref(bin);
    if (appsrc == nullptr) return;
    GstAppSrc* src = GST_APP_SRC(appsrc);
    int fps_n = 0, fps_d = 1;
    gst_util_double_to_fraction(impl->options.fps, &fps_n, &fps_d);
    GstCaps* caps =
        gst_caps_new_simple("video/x-raw", "format", G_TYPE_STRING, "BGR", "width", G_TYPE_INT,
                            impl->size.width, "height", G_TYPE_INT, impl->size.height, "framerate",
                            GST_TYPE_FRACTION, fps_n, fps_d, nullptr);
    gst_app_src_set_caps(src, caps);
    gst_caps_unref(caps);
    // A live camera drops old frames rather than queueing them when the encoder lags.
    gst_app_src_set_max_buffers(src, 2);
    gst_app_src_set_leaky_type(src, GST_APP_LEAKY_TYPE_DOWNSTREAM);
    g_signal_connect(media, "unprepared", G_CALLBACK(&Impl::OnMediaUnprepared), m);

    GstRTSPMedia* old_media = nullptr;
    GstElement* old_appsrc = nullptr;
    {
      std::lock_guard<std::mutex> lock(impl->mutex);
      old_media = m->media;
      old_appsrc = m->appsrc;
      m->media = GST_RTSP_MEDIA(g_object_ref(media));
      m->media_gone = false;
      m->appsrc = appsrc;
    }
    impl->media_changed.notify_all();
    if (old_media != nullptr) {
      g_signal_handlers_disconnect_by_data(old_media, m);
      g_object_unref(old_media);
    }
    if (old_appsrc != nullptr) gst_object_unref(old_appsrc);
  }

  // The last client of a shared media left (or StopMount removed it): stop feeding it.
  static void OnMediaUnprepared(GstRTSPMedia* media, gpointer data) {
    auto* m = static_cast<Mount*>(data);
    GstElement* appsrc = nullptr;
    {
      std::lock_guard<std::mutex> lock(m->impl->mutex);
      if (m->media != media) return;
      std::swap(appsrc, m->appsrc);
      m->media_gone = true;
    }
    m->impl->media_changed.notify_all();
    if (appsrc != nullptr) gst_object_unref(appsrc);
  }

  // Waits a little for media pipelines torn down on the server's media threads, so that no
  // "unprepared" callback runs after the Impl is gone.
  void WaitForMediaGone() {
    std::unique_lock<std::mutex> lock(mutex);
    media_changed.wait_for(lock, std::chrono::seconds(3), [this] {
      for (const Mount& m : mounts) {
        if (m.media != nullptr && !m.media_gone) return false;
      }
      return true;
    });
  }

  // --- feeding (feeder thread) ---

  Clock::time_point DueTime(int side, int64_t k) const {
    const double t_s =
        static_cast<double>(k) / options.fps + (side == 1 ? options.right_delay_s : 0.0);
    return start_time +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s));
  }

  void FeedLoop() {
    const auto period = std::chrono::duration<double>(1.0 / options.fps);
    int64_t next[2] = {0, 0};
    std::unique_lock<std::mutex> lock(feeder_mutex);
    while (true) {
      const int side = DueTime(0, next[0]) <= DueTime(1, next[1]) ? 0 : 1;
      const Clock::time_point due = DueTime(side, next[side]);
      if (feeder_wake.wait_until(lock, due, [this] { return stopping; })) return;
      lock.unlock();
      const int64_t k = next[side]++;
      // Late by a whole period (a stalled machine): drop the frame as a camera would, rather
      // than sending a burst.
      if (Clock::now() - due < period) PushFrame(mounts[side], k);
      lock.lock();
    }
  }

  void PushFrame(Mount& m, int64_t k) {
    GstElement* appsrc = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (m.appsrc != nullptr) appsrc = GST_ELEMENT(gst_object_ref(m.appsrc));
    }
    if (appsrc == nullptr) return;
    // GStreamer's BGR rows are padded to 4 bytes; draw straight into the buffer.
    const int stride = (size.width * 3 + 3) & ~3;
    GstBuffer* buffer =
        gst_buffer_new_allocate(nullptr, static_cast<gsize>(stride) * size.height, nullptr);
    GstMapInfo map;
    gst_buffer_map(buffer, &map, GST_MAP_WRITE);
    cv::Mat image(size, CV_8UC3, map.data, stride);
    const std::vector<cv::Mat>& frames = *m.frames;
    frames[static_cast<size_t>(k) % frames.size()].copyTo(image);
    const uint32_t code = static_cast<uint32_t>(k) & kFrameCodeMask;
    StampFrameCode(&image, code);
    gst_buffer_unmap(buffer, &map);

    // Record first: the client may read the frame before push_buffer returns.
    {
      std::lock_guard<std::mutex> lock(mutex);
      m.push_times[code] = Clock::now();
      if (m.push_times.size() > kKeptPushTimes) m.push_times.erase(m.push_times.begin());
    }
    const GstFlowReturn flow = gst_app_src_push_buffer(GST_APP_SRC(appsrc), buffer);
    gst_object_unref(appsrc);
    if (flow != GST_FLOW_OK) {
      std::lock_guard<std::mutex> lock(mutex);
      m.push_times.erase(code);
    }
  }

  RtspTestServerOptions options;
  cv::Size size;
  std::string launch;
  int port = 0;

  GMainContext* context = nullptr;
  GMainLoop* loop = nullptr;
  GstRTSPServer* server = nullptr;
  GstRTSPMountPoints* mount_points = nullptr;
  GSource* server_source = nullptr;
  GSource* cleanup_source = nullptr;
  std::thread loop_thread;

  std::mutex control_mutex;  // one StopMount or RestartMount at a time
  std::mutex mutex;          // guards the mounts' factory, media, appsrc and push_times
  std::condition_variable media_changed;
  Mount mounts[2];

  Clock::time_point start_time;
  std::mutex feeder_mutex;
  std::condition_variable feeder_wake;
  bool stopping = false;
  std::thread feeder_thread;
};

RtspTestServer::RtspTestServer(RtspTestServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {
  impl_->Start();
}

RtspTestServer::~RtspTestServer() = default;

int RtspTestServer::port() const { return impl_->port; }

std::string RtspTestServer::Url(Side side) const {
  return "rtsp://127.0.0.1:" + std::to_string(impl_->port) + MountPath(side);
}

std::optional<std::chrono::steady_clock::time_point> RtspTestServer::PushTime(Side side,
                                                                              uint32_t code) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto& times = impl_->mounts[side == Side::kLeft ? 0 : 1].push_times;
  const auto it = times.find(code & kFrameCodeMask);
  if (it == times.end()) return std::nullopt;
  return it->second;
}

int RtspTestServer::PushedAfter(Side side, uint32_t code, Clock::time_point by) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto& times = impl_->mounts[side == Side::kLeft ? 0 : 1].push_times;
  int count = 0;
  for (auto it = times.upper_bound(code & kFrameCodeMask); it != times.end(); ++it) {
    if (it->second <= by) ++count;
  }
  return count;
}

void RtspTestServer::StopMount(Side side, StopMode mode) {
  std::lock_guard<std::mutex> control(impl_->control_mutex);
  impl_->Stop({&impl_->mounts[side == Side::kLeft ? 0 : 1]}, mode == StopMode::kEndOfStream);
}

void RtspTestServer::RestartMount(Side side) {
  std::lock_guard<std::mutex> control(impl_->control_mutex);
  Impl::Mount& m = impl_->mounts[side == Side::kLeft ? 0 : 1];
  impl_->RunOnLoop([&] {
    {
      std::lock_guard<std::mutex> lock(impl_->mutex);
      if (m.factory != nullptr) return;  // running
    }
    impl_->MountOnLoop(m);
  });
}

}  // namespace lookout::testing
