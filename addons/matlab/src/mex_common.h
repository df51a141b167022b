// Shared helpers of the grl_env and grl_agent MEX functions (manual 9; config facts 5.1, 5.2).
//
// Every call runs inside one try block; errors are turned into a message first and raised with
// mexErrMsgIdAndTxt only after every C++ object of the call is gone, because Matlab unwinds with
// longjmp and Octave with its own exception, neither of which C++ destructors may depend on.
#pragma once

#include <mex.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "grl/core/tree.h"
#include "grl/core/types.h"

namespace grl::mex {

// An error meant for the user: its text is the whole message.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline std::string string_arg(const mxArray* a) {
  if (a == nullptr || !mxIsChar(a)) return "";
  char* s = mxArrayToString(a);
  if (s == nullptr) return "";
  std::string out(s);
  mxFree(s);
  return out;
}

inline bool is_real_double(const mxArray* a) {
  return a != nullptr && mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a);
}

// A real double vector (row, column or scalar); `what` names it in errors.
inline Vector vector_arg(const mxArray* a, const char* invalid) {
  if (!is_real_double(a) || mxGetNumberOfDimensions(a) > 2 ||
      (mxGetM(a) > 1 && mxGetN(a) > 1)) {
    throw UserError(invalid);
  }
  const size_t n = mxGetNumberOfElements(a);
  Vector v(static_cast<Eigen::Index>(n));
  const double* d = mxGetPr(a);
  for (size_t i = 0; i < n; ++i) v[static_cast<Eigen::Index>(i)] = d[i];
  return v;
}

inline double scalar_arg(const mxArray* a, const char* invalid) {
  if (!is_real_double(a) || mxGetNumberOfElements(a) != 1) throw UserError(invalid);
  return mxGetScalar(a);
}

inline mxArray* row(const Vector& v) {
  mxArray* a = mxCreateDoubleMatrix(1, static_cast<mwSize>(v.size()), mxREAL);
  double* d = mxGetPr(a);
  for (Eigen::Index i = 0; i < v.size(); ++i) d[i] = v[i];
  return a;
}

inline void check_outputs(int nlhs, int most) {
  if (nlhs > most) throw UserError("Too many output arguments.");
}

inline void check_inputs(int nrhs, int most) {
  if (nrhs > most) throw UserError("Too many input arguments.");
}

// Loads and instantiates a configuration file.
inline std::unique_ptr<ConfigTree> load(const std::string& file) {
  auto tree = std::make_unique<ConfigTree>();
  tree->load_file(file);
  tree->instantiate();
  return tree;
}

}  // namespace grl::mex

// Runs `body` and raises its error (if any) after it has returned.
#define GRL_MEX_GUARDED(id, body)                                 \
  do {                                                            \
    std::string grl_mex_error;                                    \
    try {                                                         \
      body;                                                       \
    } catch (const std::exception& e) {                           \
      grl_mex_error = e.what();                                   \
    } catch (...) {                                               \
      grl_mex_error = "Unknown error.";                           \
    }                                                             \
    if (!grl_mex_error.empty()) {                                 \
      static char grl_mex_buffer[4096];                           \
      std::snprintf(grl_mex_buffer, sizeof(grl_mex_buffer), "%s", \
                    grl_mex_error.c_str());                       \
      grl_mex_error.clear();                                      \
      grl_mex_error.shrink_to_fit();                              \
      mexErrMsgIdAndTxt(id, "%s", grl_mex_buffer);                \
    }                                                             \
  } while (0)
