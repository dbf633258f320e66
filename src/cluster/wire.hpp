#pragma once
// The bytes a cluster's ranks exchange (no MPI here, so it is tested without it): controller
// specs one way, scenario scores and loop requirements back, doubles bit for bit. A struct that
// gains a field fails a size check in wire.cpp until the field is carried here too.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/batch.hpp"
#include "engine/controller_spec.hpp"

namespace tras::cluster {

class Writer {
 public:
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void pod(const T& v) { raw(&v, sizeof v); }
  void raw(const void* p, std::size_t n);
  void str(const std::string& s);
  const std::vector<char>& bytes() const { return buf_; }

 private:
  std::vector<char> buf_;
};

/// Reads what a Writer wrote; running past the end is a std::runtime_error.
class Reader {
 public:
  Reader(const char* p, std::size_t n) : p_(p), end_(p + n) {}
  template <class T>
  requires std::is_trivially_copyable_v<T> T pod() {
    T v;
    raw(&v, sizeof v);
    return v;
  }
  void raw(void* p, std::size_t n);
  std::string str();
  bool done() const { return p_ == end_; }

 private:
  const char* p_;
  const char* end_;
};

void write(Writer& w, const engine::ControllerSpec& c);
engine::ControllerSpec readControllerSpec(Reader& r);
void write(Writer& w, const engine::ScenarioScore& s);
engine::ScenarioScore readScenarioScore(Reader& r);
/// A slice's runs and owned loop requirements (begin/end travel in the request).
void write(Writer& w, const engine::BatchSlice& s);
engine::BatchSlice readBatchSlice(Reader& r, std::size_t begin, std::size_t end);

}  // namespace tras::cluster
