// Exporters write rows of named fields (transition logs); importers read them back.
#pragma once

#include <string>
#include <vector>

#include "grl/core/configurable.h"

namespace grl {

class Exporter : public Configurable {
 public:
  // The fields the caller can supply, in the order write() receives them.
  virtual void init(const std::vector<std::string>& fields) = 0;
  // Opens the output for `variant` ("learn", "test" or ""); append=false starts a new run.
  virtual void open(const std::string& variant = "", bool append = false) = 0;
  virtual void write(const std::vector<Vector>& values) = 0;
  virtual void close() {}
};

class Importer : public Configurable {
 public:
  virtual void init(const std::vector<std::string>& fields) = 0;
  virtual void open(const std::string& variant = "") = 0;
  // Reads one row; false at the end of the file.
  virtual bool read(std::vector<Vector>* values) = 0;
};

}  // namespace grl
