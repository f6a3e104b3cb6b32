#include "real/tcp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "common/error.h"

namespace kittwin::real {
namespace {

int TimeoutMs(double timeout_s) {
  if (timeout_s <= 0) return 0;
  return static_cast<int>(std::ceil(timeout_s * 1000.0));
}

}  // namespace

TcpSocket& TcpSocket::operator=(TcpSocket&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

TcpSocket TcpSocket::Connect(const std::string& host, int port, double timeout_s) {
  const std::string where = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* result = nullptr;
  const int gai = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &result);
  if (gai != 0 || result == nullptr) {
    throw RuntimeFailure("cannot resolve " + where + ": " + gai_strerror(gai));
  }
  const int fd = socket(result->ai_family, result->ai_socktype | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    freeaddrinfo(result);
    throw RuntimeFailure("socket() failed for " + where + ": " + std::strerror(errno));
  }
  TcpSocket sock(fd);
  const int flags = fcntl(fd, F_GETFL, 0);
  fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  int rc = connect(fd, result->ai_addr, result->ai_addrlen);
  freeaddrinfo(result);
  if (rc != 0 && errno != EINPROGRESS) {
    throw RuntimeFailure("cannot connect to " + where + ": " + std::strerror(errno));
  }
  if (rc != 0) {
    pollfd p{fd, POLLOUT, 0};
    rc = poll(&p, 1, TimeoutMs(timeout_s));
    if (rc == 0) {
      throw RuntimeFailure("cannot connect to " + where + ": no answer within " +
                           std::to_string(timeout_s) + " s");
    }
    int err = 0;
    socklen_t len = sizeof(err);
    getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
    if (rc < 0 || err != 0) {
      throw RuntimeFailure("cannot connect to " + where + ": " + std::strerror(err ? err : errno));
    }
  }
  fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return sock;
}

bool TcpSocket::SendAll(const void* data, size_t size) {
  if (fd_ < 0) return false;
  const auto* p = static_cast<const uint8_t*>(data);
  while (size > 0) {
    const ssize_t n = send(fd_, p, size, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

long TcpSocket::Receive(void* buffer, size_t size, double timeout_s) {
  if (fd_ < 0) return -2;
  pollfd p{fd_, POLLIN, 0};
  int rc;
  do {
    rc = poll(&p, 1, TimeoutMs(timeout_s));
  } while (rc < 0 && errno == EINTR);
  if (rc == 0) return -1;
  if (rc < 0) return -2;
  ssize_t n;
  do {
    n = recv(fd_, buffer, size, 0);
  } while (n < 0 && errno == EINTR);
  if (n < 0) return -2;
  return static_cast<long>(n);
}

void TcpSocket::ShutdownWrite() {
  if (fd_ >= 0) shutdown(fd_, SHUT_WR);
}

void TcpSocket::Close() {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
}

TcpListener::TcpListener(int port, const std::string& address) {
  fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw RuntimeFailure(std::string("socket() failed: ") + std::strerror(errno));
  int one = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1) {
    Close();
    throw RuntimeFailure("bad listen address " + address);
  }
  if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || listen(fd_, 4) != 0) {
    const std::string err = std::strerror(errno);
    Close();
    throw RuntimeFailure("cannot listen on " + address + ":" + std::to_string(port) + ": " + err);
  }
  socklen_t len = sizeof(addr);
  getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}

TcpListener::~TcpListener() { Close(); }

void TcpListener::Close() {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
}

TcpSocket TcpListener::Accept(double timeout_s) {
  if (fd_ < 0) return TcpSocket();
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, TimeoutMs(timeout_s)) <= 0) return TcpSocket();
  const int fd = accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return TcpSocket();
  int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return TcpSocket(fd);
}

}  // namespace kittwin::real
