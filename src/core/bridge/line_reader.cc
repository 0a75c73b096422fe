#include "core/bridge/line_reader.h"

#include "core/bridge/socket_address.h"
#include "core/util/check.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <thread>

#include <arpa/inet.h>
#include <fcntl.h>
#include <gps.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

namespace lookout {
namespace {

std::string Why() { return std::strerror(errno); }

int PollMs(double timeout_s) { return static_cast<int>(std::ceil(std::max(0.0, timeout_s) * 1e3)); }

// Splits received bytes into lines; a datagram's end also ends a line.
class LineSplitter {
 public:
  void Add(const char* data, size_t size, bool ends_line) {
    for (size_t i = 0; i < size; ++i) {
      const char c = data[i];
      if (c == '\n') {
        Flush();
      } else if (c != '\r') {
        partial_ += c;
        if (partial_.size() > 16384) Flush();  // no line end in sight: garbage, cut it up
      }
    }
    if (ends_line) Flush();
  }
  std::optional<std::string> Take() {
    if (lines_.empty()) return std::nullopt;
    std::string line = std::move(lines_.front());
    lines_.pop_front();
    return line;
  }

 private:
  void Flush() {
    if (!partial_.empty()) lines_.push_back(std::move(partial_));
    partial_.clear();
  }
  std::string partial_;
  std::deque<std::string> lines_;
};

// A socket, a serial port: bytes from a file descriptor.
class FdReader : public LineReader {
 public:
  FdReader(int fd, std::string url, bool datagrams)
      : fd_(fd), url_(std::move(url)), datagrams_(datagrams) {}
  ~FdReader() override { close(fd_); }

  std::optional<std::string> ReadLine(double timeout_s) override {
    if (auto line = lines_.Take()) return line;
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, PollMs(timeout_s));
    if (ready < 0 && errno != EINTR) throw Error(url_ + ": " + Why());
    if (ready <= 0) return std::nullopt;
    char buffer[65536];
    const ssize_t n = read(fd_, buffer, sizeof(buffer));
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) return std::nullopt;
      throw Error(url_ + ": " + Why());
    }
    if (n == 0 && !datagrams_) throw Error(url_ + ": the other end closed the connection");
    lines_.Add(buffer, static_cast<size_t>(n), datagrams_);
    return lines_.Take();
  }

 private:
  int fd_;
  std::string url_;
  bool datagrams_;
  LineSplitter lines_;
};

std::unique_ptr<LineReader> OpenUdp(const Endpoint& e) {
  socklen_t length = 0;
  const sockaddr_storage address = ResolveEndpoint(e, SOCK_DGRAM, true, &length);
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw Error(e.url + ": " + Why());
  const int rc = bind(fd, reinterpret_cast<const sockaddr*>(&address), length);
  const int bind_errno = errno;
  if (rc != 0) {
    close(fd);
    errno = bind_errno;
    throw Error(e.url + ": cannot listen on UDP port " + std::to_string(e.port) + ": " + Why() +
                (bind_errno == EADDRINUSE ? " (another program receives on it)" : ""));
  }
  return std::make_unique<FdReader>(fd, e.url, true);
}

std::unique_ptr<LineReader> OpenTcp(const Endpoint& e) {
  socklen_t length = 0;
  const sockaddr_storage address = ResolveEndpoint(e, SOCK_STREAM, false, &length);
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  const int rc = fd < 0 ? -1 : connect(fd, reinterpret_cast<const sockaddr*>(&address), length);
  const int connect_errno = errno;
  if (rc != 0) {
    if (fd >= 0) close(fd);
    errno = connect_errno;
    throw Error(e.url + ": cannot connect: " + Why());
  }
  return std::make_unique<FdReader>(fd, e.url, false);
}

speed_t BaudConstant(int baud) {
  switch (baud) {
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    default:
      return B230400;
  }
}

std::unique_ptr<LineReader> OpenSerial(const Endpoint& e) {
  const int fd = open(e.path.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw Error(e.url + ": cannot open " + e.path + ": " + Why());
  termios tio{};
  if (tcgetattr(fd, &tio) == 0) {  // a plain file or pipe (tests) has no line settings
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    cfsetispeed(&tio, BaudConstant(e.baud));
    cfsetospeed(&tio, BaudConstant(e.baud));
    if (tcsetattr(fd, TCSANOW, &tio) != 0) {
      const std::string why = Why();
      close(fd);
      throw Error(e.url + ": cannot set " + std::to_string(e.baud) + " baud: " + why);
    }
  }
  return std::make_unique<FdReader>(fd, e.url, false);
}

// gpsd's NMEA stream through libgps (WATCH_NMEA): gpsd's own JSON replies are skipped.
class GpsdReader : public LineReader {
 public:
  explicit GpsdReader(const Endpoint& e) : url_(e.url) {
    const std::string port = std::to_string(e.port);
    if (gps_open(e.host.c_str(), port.c_str(), &data_) != 0) {
      throw Error(url_ + ": cannot reach gpsd: " + gps_errstr(errno));
    }
    if (gps_stream(&data_, WATCH_ENABLE | WATCH_NMEA, nullptr) != 0) {
      const std::string why = gps_errstr(errno);
      gps_close(&data_);
      throw Error(url_ + ": gpsd refused the NMEA watch: " + why);
    }
    open_ = true;
  }
  ~GpsdReader() override {
    if (!open_) return;
    gps_stream(&data_, WATCH_DISABLE, nullptr);
    gps_close(&data_);
  }

  std::optional<std::string> ReadLine(double timeout_s) override {
    while (true) {
      if (auto line = lines_.Take()) {
        if (!line->empty() && line->front() == '{') continue;  // gpsd's JSON
        return line;
      }
      if (!gps_waiting(&data_, PollMs(timeout_s) * 1000)) return std::nullopt;
      char buffer[4096] = {0};
      const int n = gps_read(&data_, buffer, sizeof(buffer) - 1);
      if (n < 0) throw Error(url_ + ": gpsd closed the connection");
      lines_.Add(buffer, std::strlen(buffer), true);
    }
  }

 private:
  std::string url_;
  gps_data_t data_{};
  bool open_ = false;
  LineSplitter lines_;
};

// A log: plain sentences, read at once, or a recording's nav.nmea ("<time_s> <sentence>"),
// replayed on the steady clock from its first time so a live pipeline sees it as it came.
class FileReader : public LineReader {
 public:
  explicit FileReader(const Endpoint& e) : url_(e.url), in_(e.path) {
    LOOKOUT_CHECK(in_) << e.url << ": cannot read " << e.path;
  }
  std::optional<std::string> ReadLine(double timeout_s) override {
    if (!pending_) {
      std::string line;
      if (!std::getline(in_, line)) throw Error(url_ + ": end of the file");
      if (!line.empty() && line.back() == '\r') line.pop_back();
      pending_ = Split(line);
    }
    if (pending_->time_s) {
      if (!first_time_s_) {
        first_time_s_ = *pending_->time_s;
        start_ = std::chrono::steady_clock::now();
      }
      const auto due =
          start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(*pending_->time_s - *first_time_s_));
      const auto limit = std::chrono::steady_clock::now() +
                         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(std::max(0.0, timeout_s)));
      std::this_thread::sleep_until(std::min(due, limit));
      if (std::chrono::steady_clock::now() < due) return std::nullopt;
    }
    std::string sentence = std::move(pending_->sentence);
    pending_.reset();
    return sentence;
  }

 private:
  struct Line {
    std::optional<double> time_s;
    std::string sentence;
  };
  static Line Split(const std::string& line) {
    const size_t space = line.find(' ');
    if (space != std::string::npos && space > 0 && space + 1 < line.size() &&
        (line[space + 1] == '$' || line[space + 1] == '!')) {
      char* end = nullptr;
      const double t = std::strtod(line.c_str(), &end);
      if (end == line.c_str() + space && std::isfinite(t)) return {t, line.substr(space + 1)};
    }
    return {std::nullopt, line};
  }

  std::string url_;
  std::ifstream in_;
  std::optional<Line> pending_;
  std::optional<double> first_time_s_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::unique_ptr<LineReader> OpenLineReader(const Endpoint& e) {
  switch (e.kind) {
    case EndpointKind::kUdp:
      return OpenUdp(e);
    case EndpointKind::kTcp:
      return OpenTcp(e);
    case EndpointKind::kSerial:
      return OpenSerial(e);
    case EndpointKind::kGpsd:
      return std::make_unique<GpsdReader>(e);
    case EndpointKind::kFile:
      return std::make_unique<FileReader>(e);
    case EndpointKind::kTcpServer:
      break;
  }
  throw Error(e.url + ": a tcp-server:// endpoint is an output (inputs: tcp://HOST:PORT)");
}

}  // namespace lookout
