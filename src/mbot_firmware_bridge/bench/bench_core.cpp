// Benchmark (not a test): serial decoder throughput and odometry step rate. Prints a table.
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "mbot_firmware_bridge/diff_drive_odometry.h"
#include "mbot_firmware_bridge/serial_protocol.h"

namespace s = mbot_firmware_bridge::serial;
using Clock = std::chrono::steady_clock;

namespace {
std::vector<uint8_t> stream(double garbage_fraction, size_t bytes, size_t* frames) {
  std::mt19937 rng(3);
  std::vector<uint8_t> out;
  *frames = 0;
  s::Encoders e;
  s::Imu imu;
  while (out.size() < bytes) {
    if (std::uniform_real_distribution<double>(0, 1)(rng) < garbage_fraction) {
      for (int i = 0; i < 40; ++i) out.push_back(static_cast<uint8_t>(rng()));
    } else {
      const auto f = (*frames % 2) ? s::encode(s::Topic::kImu, imu) : s::encode(s::Topic::kEncoders, e);
      out.insert(out.end(), f.begin(), f.end());
      ++*frames;
    }
  }
  return out;
}
}  // namespace

int main() {
  std::printf("%-34s %14s %14s\n", "benchmark", "throughput", "per item");
  for (double g : {0.0, 0.3}) {
    size_t frames = 0;
    const auto bytes = stream(g, 50u << 20, &frames);
    s::FrameDecoder d;
    std::vector<s::Packet> out;
    out.reserve(frames);
    const auto t0 = Clock::now();
    for (size_t pos = 0; pos < bytes.size(); pos += 4096)
      d.feed(&bytes[pos], std::min<size_t>(4096, bytes.size() - pos), &out);
    const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
    char name[64];
    std::snprintf(name, sizeof(name), "decode, %2.0f%% garbage chunks", 100 * g);
    std::printf("%-34s %10.1f MB/s %11.1f ns/frame\n", name, bytes.size() / sec / 1e6,
                1e9 * sec / static_cast<double>(out.size()));
  }
  mbot_firmware_bridge::DiffDriveOdometry odo;
  const int n = 10000000;
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) odo.update(10 + (i & 3), 12, 0.0045, 0.1);
  const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%-34s %10.2f M/s  %11.1f ns/step   (x=%.1f)\n", "gyrodometry update", n / sec / 1e6,
              1e9 * sec / n, odo.pose().x);
  return 0;
}
