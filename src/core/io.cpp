#include "grl/core/io.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "grl/core/errors.h"

namespace grl {

namespace {
std::string reason() { return errno ? std::strerror(errno) : "write failed"; }
}  // namespace

void write_file_atomically(const std::string& path, const std::string& data) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  errno = 0;
  FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) throw Error("cannot write '" + path + "': " + reason());
  const size_t written = std::fwrite(data.data(), 1, data.size(), f);
  const bool ok = written == data.size() && std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const std::string why = reason();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(temp.c_str());
    throw Error("writing '" + path + "' failed: " + why);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string r = reason();
    std::remove(temp.c_str());
    throw Error("cannot replace '" + path + "': " + r);
  }
}

AtomicOutputFile::~AtomicOutputFile() { discard(); }

void AtomicOutputFile::open(const std::string& path) {
  discard();
  path_ = path;
  temp_ = path + ".part";
  errno = 0;
  out_.open(temp_, std::ios::out | std::ios::trunc);
  if (!out_) throw Error("cannot write '" + path + "': " + reason());
}

void AtomicOutputFile::write(const std::string& text) {
  if (!out_.is_open()) return;
  errno = 0;
  out_ << text;
  out_.flush();
  if (!out_) {
    const std::string why = reason();
    discard();
    throw Error("writing '" + path_ + "' failed: " + why);
  }
}

void AtomicOutputFile::commit() {
  if (!out_.is_open()) return;
  out_.close();
  if (!out_ || std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::string why = reason();
    std::remove(temp_.c_str());
    throw Error("cannot finish '" + path_ + "': " + why);
  }
}

void AtomicOutputFile::discard() {
  if (!out_.is_open()) return;
  out_.close();
  std::remove(temp_.c_str());
}

}  // namespace grl
