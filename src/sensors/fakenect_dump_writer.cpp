#include "wheelchair_nav/sensors/fakenect_dump_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace wheelchair_nav {

FakenectDumpWriter::FakenectDumpWriter(std::string directory) : directory_(std::move(directory)) {
  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error) throw std::runtime_error("fakenect dump: cannot create " + directory_ + ": " + error.message());
  index_.open(directory_ + "/INDEX.txt", std::ios::out | std::ios::trunc);
  if (!index_) throw std::runtime_error("fakenect dump: cannot write " + directory_ + "/INDEX.txt");
}

void FakenectDumpWriter::addDepth(double time_s, uint32_t device_timestamp, const std::vector<uint16_t>& raw, int width,
                                  int height) {
  if (width <= 0 || height <= 0 || raw.size() != static_cast<size_t>(width) * height)
    throw std::invalid_argument("fakenect dump: a depth frame of " + std::to_string(raw.size()) + " pixels is not " +
                                std::to_string(width) + " x " + std::to_string(height));
  if (!std::isfinite(time_s) || (frames_ > 0 && !(time_s > last_time_)))
    throw std::invalid_argument("fakenect dump: frame times must be finite and increasing");
  // fakenect parses the name with "%c-%lf-%u-%*s": the time as a decimal, then the timestamp.
  char name[96];
  std::snprintf(name, sizeof(name), "d-%.6f-%u.pgm", time_s, device_timestamp);
  const std::string path = directory_ + "/" + name;
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  const std::string header = "P5 " + std::to_string(width) + " " + std::to_string(height) + " 65535\n";
  file.write(header.data(), static_cast<std::streamsize>(header.size()));
  file.write(reinterpret_cast<const char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(uint16_t)));
  if (!file) throw std::runtime_error("fakenect dump: cannot write " + path);
  index_ << name << '\n';
  index_.flush();
  if (!index_) throw std::runtime_error("fakenect dump: cannot write " + directory_ + "/INDEX.txt");
  last_time_ = time_s;
  ++frames_;
}

}  // namespace wheelchair_nav
