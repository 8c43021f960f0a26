#include "mbot_firmware_bridge/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mbot_firmware_bridge {
namespace {
speed_t baudConstant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    default: return B115200;
  }
}
std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }
}  // namespace

bool SerialPort::open(const std::string& path, int baud, std::string* why) {
  close();
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *why = errnoText(("open " + path).c_str());
    return false;
  }
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    *why = errnoText(("tcgetattr " + path).c_str());
    ::close(fd);
    return false;
  }
  cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, baudConstant(baud));
  cfsetospeed(&tio, baudConstant(baud));
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    *why = errnoText(("tcsetattr " + path).c_str());
    ::close(fd);
    return false;
  }
  tcflush(fd, TCIOFLUSH);
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0) {
    dev_ = st.st_dev;
    ino_ = st.st_ino;
    rdev_ = st.st_rdev;
  }
  fd_ = fd;
  path_ = path;
  return true;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

ssize_t SerialPort::read(uint8_t* buf, size_t n, std::string* why) {
  if (fd_ < 0) {
    *why = "not open";
    return -1;
  }
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, 0);
  if (r < 0) {
    if (errno == EINTR) return 0;
    *why = errnoText("poll");
    return -1;
  }
  if (r == 0) return 0;
  if (p.revents & (POLLERR | POLLNVAL)) {
    *why = "device error";
    return -1;
  }
  const ssize_t got = ::read(fd_, buf, n);
  if (got > 0) return got;
  if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0;
  // Readable but 0 bytes, or EIO: the other end hung up (USB unplugged, pty master closed).
  *why = got == 0 ? std::string("hang-up") : errnoText("read");
  return -1;
}

bool SerialPort::write(const std::vector<uint8_t>& data, std::string* why, int timeout_ms) {
  if (fd_ < 0) {
    *why = "not open";
    return false;
  }
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd_, data.data() + done, data.size() - done);
    if (w > 0) {
      done += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) {
        *why = "write timed out";
        return false;
      }
      continue;
    }
    *why = errnoText("write");
    return false;
  }
  return true;
}

bool SerialPort::stillPresent() const {
  if (fd_ < 0) return false;
  struct stat st{};
  if (::stat(path_.c_str(), &st) != 0) return false;
  return st.st_dev == dev_ && st.st_ino == ino_ && st.st_rdev == rdev_;
}

}  // namespace mbot_firmware_bridge
