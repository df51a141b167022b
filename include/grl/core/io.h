// File output that never leaves a half-written file: data goes to a temporary file next to the
// target, which is renamed over it only when complete.
#pragma once

#include <fstream>
#include <string>

namespace grl {

// Writes `data` to `path` atomically. Throws Error naming the file on failure (e.g. disk full).
void write_file_atomically(const std::string& path, const std::string& data);

// A text file written line by line into "<path>.part" and renamed to `path` by commit(). If the
// object is destroyed without commit() (e.g. after an error), the partial file is removed.
class AtomicOutputFile {
 public:
  AtomicOutputFile() = default;
  explicit AtomicOutputFile(const std::string& path) { open(path); }
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  void open(const std::string& path);
  bool is_open() const { return out_.is_open(); }
  // Appends text and flushes; throws Error on a write failure.
  void write(const std::string& text);
  void commit();
  void discard();
  const std::string& path() const { return path_; }

 private:
  std::string path_, temp_;
  std::ofstream out_;
};

}  // namespace grl
