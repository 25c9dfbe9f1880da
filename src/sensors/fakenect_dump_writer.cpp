#include "wheelchair_nav/sensors/fakenect_dump_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "wheelchair_nav/common/atomic_file.hpp"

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
  std::string frame = "P5 " + std::to_string(width) + " " + std::to_string(height) + " 65535\n";
  frame.append(reinterpret_cast<const char*>(raw.data()), raw.size() * sizeof(uint16_t));
  // Whole or not at all, and listed in INDEX.txt only once it is on the disk.
  try {
    writeFileAtomically(path, frame);
  } catch (const FileSaveError& e) {
    throw std::runtime_error(std::string("fakenect dump: ") + e.what());
  }
  index_ << name << '\n';
  index_.flush();
  if (!index_) throw std::runtime_error("fakenect dump: cannot write " + directory_ + "/INDEX.txt");
  last_time_ = time_s;
  ++frames_;
}

}  // namespace wheelchair_nav
