#include "core/bridge/nmea_output.h"

#include "core/bridge/socket_address.h"
#include "core/util/check.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace lookout {
namespace {

std::string Why() { return std::strerror(errno); }

class UdpOutput : public NmeaOutput {
 public:
  explicit UdpOutput(const Endpoint& e) {
    status_.url = e.url;
    LOOKOUT_CHECK(!e.host.empty()) << e.url << ": a UDP output needs a host (udp://HOST:PORT)";
    to_ = ResolveEndpoint(e, SOCK_DGRAM, false, &to_length_);
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    LOOKOUT_CHECK(fd_ >= 0) << e.url << ": " << Why();
    const int on = 1;  // a broadcast address (x.x.x.255) needs it; harmless otherwise
    setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof(on));
  }
  ~UdpOutput() override { close(fd_); }
  void Send(const std::string& sentence) override {
    const std::string line = sentence + "\r\n";
    ++status_.sentences;
    if (sendto(fd_, line.data(), line.size(), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&to_),
               to_length_) < 0) {
      ++status_.failed;
      status_.error = Why();
    }
  }
  NmeaOutputStatus status() const override { return status_; }

 private:
  int fd_ = -1;
  sockaddr_storage to_{};
  socklen_t to_length_ = 0;
  NmeaOutputStatus status_;
};

class TcpServerOutput : public NmeaOutput {
 public:
  explicit TcpServerOutput(const Endpoint& e) {
    status_.url = e.url;
    socklen_t length = 0;
    const sockaddr_storage address = ResolveEndpoint(e, SOCK_STREAM, true, &length);
    listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    LOOKOUT_CHECK(listen_fd_ >= 0) << e.url << ": " << Why();
    const int on = 1;
    setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof(on));
    if (bind(listen_fd_, reinterpret_cast<const sockaddr*>(&address), length) != 0 ||
        listen(listen_fd_, 2 * kMaxNmeaClients) != 0) {
      const std::string why = Why();
      close(listen_fd_);
      throw Error(e.url + ": cannot serve on TCP port " + std::to_string(e.port) + ": " + why);
    }
  }
  ~TcpServerOutput() override {
    for (int fd : clients_) close(fd);
    close(listen_fd_);
  }
  void Send(const std::string& sentence) override {
    Accept();
    const std::string line = sentence + "\r\n";
    ++status_.sentences;
    for (size_t i = 0; i < clients_.size();) {
      const ssize_t sent = send(clients_[i], line.data(), line.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      if (sent == static_cast<ssize_t>(line.size())) {
        ++i;
        continue;
      }
      // Gone, or too slow to take one sentence: dropped rather than waited for.
      ++status_.failed;
      status_.error = sent < 0 ? Why() : "a client too slow: dropped";
      close(clients_[i]);
      clients_.erase(clients_.begin() + static_cast<long>(i));
    }
    status_.clients = static_cast<int>(clients_.size());
  }
  NmeaOutputStatus status() const override { return status_; }

 private:
  void Accept() {
    while (true) {
      const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) return;
      if (static_cast<int>(clients_.size()) >= kMaxNmeaClients) {
        close(fd);
        ++status_.refused;
        status_.error =
            "a client refused: " + std::to_string(kMaxNmeaClients) + " are connected already";
        continue;
      }
      clients_.push_back(fd);
    }
  }
  int listen_fd_ = -1;
  std::vector<int> clients_;
  NmeaOutputStatus status_;
};

class FileOutput : public NmeaOutput {
 public:
  explicit FileOutput(const Endpoint& e) : out_(e.path, std::ios::app) {
    status_.url = e.url;
    LOOKOUT_CHECK(out_) << e.url << ": cannot write " << e.path;
  }
  void Send(const std::string& sentence) override {
    ++status_.sentences;
    out_ << sentence << "\r\n";
    out_.flush();
    if (!out_) {
      ++status_.failed;
      status_.error = "write failed (disk full?)";
      out_.clear();
    }
  }
  NmeaOutputStatus status() const override { return status_; }

 private:
  std::ofstream out_;
  NmeaOutputStatus status_;
};

}  // namespace

std::unique_ptr<NmeaOutput> OpenNmeaOutput(const Endpoint& e) {
  switch (e.kind) {
    case EndpointKind::kUdp:
      return std::make_unique<UdpOutput>(e);
    case EndpointKind::kTcpServer:
      return std::make_unique<TcpServerOutput>(e);
    case EndpointKind::kFile:
      return std::make_unique<FileOutput>(e);
    default:
      break;
  }
  throw Error(e.url + ": not an output (udp://HOST:PORT, tcp-server://[BIND]:PORT, file:PATH)");
}

}  // namespace lookout
