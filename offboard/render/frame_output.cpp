// offboard/render/frame_output.cpp — PNG files (lodepng) and the ffmpeg pipe.
#include "offboard/render/frame_output.h"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <memory>

#include <lodepng.h>

namespace hrp2::render {
namespace {

// The path in single quotes for /bin/sh.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

Status writePng(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height) {
  if (rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    return makeError(path + ": picture buffer does not match " + std::to_string(width) + "x" + std::to_string(height));
  LodePNGState state;
  lodepng_state_init(&state);
  state.info_raw.colortype = LCT_RGB;
  state.info_raw.bitdepth = 8;
  state.info_png.color.colortype = LCT_RGB;
  state.info_png.color.bitdepth = 8;
  state.encoder.auto_convert = 0;
  unsigned char* png = nullptr;
  std::size_t size = 0;
  unsigned e = lodepng_encode(&png, &size, rgb.data(), static_cast<unsigned>(width), static_cast<unsigned>(height), &state);
  lodepng_state_cleanup(&state);
  if (e == 0) e = lodepng_save_file(png, size, path.c_str());
  std::free(png);
  if (e != 0) return makeError(path + ": cannot write the PNG (" + lodepng_error_text(e) + ")");
  return Status::Ok();
}

std::string framePath(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return dir + "/" + name;
}

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    const std::string dir = end > start ? p.substr(start, end - start) : ".";
    if (access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

Expected<std::unique_ptr<VideoPipe>> VideoPipe::open(const std::string& path, int width, int height, double fps) {
  if (!onPath("ffmpeg")) return makeError("ffmpeg not found on PATH (Debian package ffmpeg: toolchain/deps.sh pictures)");
  if (width % 2 != 0 || height % 2 != 0)
    return makeError("a video needs an even width and height (H.264 yuv420p), not " + std::to_string(width) + "x" + std::to_string(height));
  char size[64];
  std::snprintf(size, sizeof size, "%dx%d -framerate %.6g", width, height, fps);
  const std::string cmd = "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " + std::string(size) +
                          " -i - -an -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p -movflags +faststart " +
                          shellQuote(path);
  std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg is an error value, not a signal
  std::FILE* p = popen(cmd.c_str(), "w");
  if (p == nullptr) return makeError("cannot start ffmpeg for " + path);
  return std::unique_ptr<VideoPipe>(new VideoPipe(p, path));
}

Status VideoPipe::write(const std::vector<unsigned char>& rgb) {
  if (pipe_ == nullptr) return makeError(path_ + ": the video is closed");
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) return makeError(path_ + ": ffmpeg stopped taking frames");
  return Status::Ok();
}

Status VideoPipe::close() {
  if (pipe_ == nullptr) return Status::Ok();
  const int st = pclose(pipe_);
  pipe_ = nullptr;
  if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
    return makeError(path_ + ": ffmpeg failed (exit status " + std::to_string(WIFEXITED(st) ? WEXITSTATUS(st) : -1) + ")");
  return Status::Ok();
}

VideoPipe::~VideoPipe() { (void)close(); }

}  // namespace hrp2::render
