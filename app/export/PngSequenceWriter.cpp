#include "app/export/PngSequenceWriter.h"

#include "core/takes/DemoTakeGenerator.h"

#include <cstdio>
#include <random>
#include <system_error>
#include <unistd.h>

namespace twh::exporter {

Result<std::unique_ptr<PngSequenceWriter>> PngSequenceWriter::open(const std::filesystem::path& dir,
                                                                   std::optional<Audio> audio) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec))
    return Error{dir.string(), 0, "already exists; a PNG sequence goes into a new folder"};
  std::unique_ptr<PngSequenceWriter> out(new PngSequenceWriter);
  out->target_ = dir;
  out->temporary_ = dir;
  out->temporary_ += ".tmp-" + std::to_string(std::random_device{}()) + std::to_string(::getpid());
  if (!std::filesystem::create_directory(out->temporary_, ec))
    return Error{dir.string(), 0, "cannot write: " + ec.message()};
  out->audio_ = std::move(audio);
  return out;
}

PngSequenceWriter::~PngSequenceWriter() {
  if (finished_ || temporary_.empty()) return;
  std::error_code ignored;
  std::filesystem::remove_all(temporary_, ignored);
}

Result<Done> PngSequenceWriter::write(const QImage& frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.png", frames_);
  const std::filesystem::path path = temporary_ / name;
  if (!frame.save(QString::fromStdString(path.string()), "PNG"))
    return Error{path.string(), 0, "could not write the PNG"};
  ++frames_;
  return Done{};
}

Result<Done> PngSequenceWriter::finish() {
  if (audio_ && !audio_->samples.empty())
    if (auto written = writeWav16(temporary_ / "audio.wav", *audio_); !written) return written;
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec)
    return Error{target_.string(), 0, "cannot move the PNG folder into place: " + ec.message()};
  finished_ = true;
  return Done{};
}

} // namespace twh::exporter
