#pragma once

#include "tests/support/TempDir.h"

#include <QImage>
#include <QRect>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

/// What a shell command printed on stdout.
inline std::string commandOutput(const std::string& command) {
  std::FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  std::array<char, 65536> buffer{};
  while (std::size_t got = std::fread(buffer.data(), 1, buffer.size(), pipe))
    out.append(buffer.data(), got);
  REQUIRE(::pclose(pipe) == 0);
  return out;
}

/// ffprobe's JSON description of a media file's streams, every frame counted.
inline nlohmann::json probeStreams(const std::filesystem::path& file) {
  return nlohmann::json::parse(commandOutput(
      "ffprobe -v error -count_frames -show_streams -of json '" + file.string() + "'"))["streams"];
}

/// One frame of a video decoded by ffmpeg at `seconds`.
inline QImage decodeFrame(const std::filesystem::path& file, double seconds) {
  const std::filesystem::path png = file.string() + "-frame.png";
  commandOutput("ffmpeg -v error -y -ss " + std::to_string(seconds) + " -i '" + file.string() +
                "' -frames:v 1 '" + png.string() + "'");
  QImage image(QString::fromStdString(png.string()));
  std::filesystem::remove(png);
  REQUIRE_FALSE(image.isNull());
  return image;
}

/// Share of the pixels in `area` that are clearly coloured (the characters and their ghost
/// hands; the background, floor, labels and burn-in are grey).
inline double colouredShare(const QImage& image, QRect area) {
  area = area.intersected(image.rect());
  long coloured = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x) {
      const QRgb p = image.pixel(x, y);
      const int high = std::max({qRed(p), qGreen(p), qBlue(p)});
      const int low = std::min({qRed(p), qGreen(p), qBlue(p)});
      coloured += high - low > 24;
    }
  return double(coloured) / double(area.width() * area.height());
}
