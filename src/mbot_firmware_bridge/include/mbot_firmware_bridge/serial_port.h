// A raw 8N1 serial device (termios), non-blocking. Core library: no ROS headers.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mbot_firmware_bridge {

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort() { close(); }
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Opens `path` raw 8N1 at `baud` (non-blocking, no flow control, no echo). False with the
  /// reason in `why` on failure.
  bool open(const std::string& path, int baud, std::string* why);
  void close();
  bool isOpen() const { return fd_ >= 0; }

  /// Reads what is available (never blocks). Returns bytes read (0: nothing now), or -1 when
  /// the device failed or hung up (the caller should close and reconnect); `why` says why.
  ssize_t read(uint8_t* buf, size_t n, std::string* why);
  /// Writes all of `data` (waits up to `timeout_ms` for room); false when the device failed.
  bool write(const std::vector<uint8_t>& data, std::string* why, int timeout_ms = 50);
  /// True when `path` still names the device that is open (it exists and is the same inode).
  bool stillPresent() const;
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  std::string path_;
  uint64_t dev_ = 0, ino_ = 0, rdev_ = 0;
};

}  // namespace mbot_firmware_bridge
