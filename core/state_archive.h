#pragma once
// A binary archive of a run's complete state, for checkpoints (exact resume): values and vectors
// of trivially copyable types, strings, nested vectors, written in one order and read back in
// the same order. A class lists its state once, in `template <class A> void state(A& a)`, calling
// a.tag(...) and a.io(member) for each member; StateWriter and StateReader both provide them. A reader that runs out of data, or meets a different tag, throws InputError
// naming the archive: a truncated or foreign checkpoint is refused, never half-loaded.
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"

namespace nlgran {

/// A loaded state that breaks an invariant (an index out of range, sizes that disagree): the
/// checkpoint is refused before anything uses it.
inline void require_state(bool ok, const std::string& what) {
  if (!ok) throw InputError("checkpoint is inconsistent: " + what);
}

class StateWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    buf_.append(p, sizeof(T));
  }
  template <class T, class A>
  void put(const std::vector<T, A>& v) {
    put(std::uint64_t(v.size()));
    if constexpr (std::is_trivially_copyable_v<T>) {
      if (!v.empty()) buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const auto& x : v) put(x);
    }
  }
  void put(const std::string& s) {
    put(std::uint64_t(s.size()));
    buf_.append(s);
  }
  template <class V>
  void put(const std::map<std::string, V>& m) {
    put(std::uint64_t(m.size()));
    for (const auto& [k, v] : m) put(k), put(v);
  }
  /// A marker checked on reading (catches a reader out of step with the writer).
  void tag(const char* name) { put(std::string(name)); }
  /// The same call on writer and reader, so that a class lists its state once (see state()).
  template <class T>
  void io(const T& v) { put(v); }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class StateReader {
 public:
  StateReader(std::string bytes, std::string origin) : buf_(std::move(bytes)), origin_(std::move(origin)) {}
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    std::memcpy(&v, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
  }
  template <class T, class A>
  void get(std::vector<T, A>& v) {
    std::uint64_t n = 0;
    get(n);
    if constexpr (std::is_trivially_copyable_v<T>) {
      if (n > (buf_.size() - pos_) / sizeof(T)) throw InputError(origin_ + ": checkpoint is truncated or damaged");
      v.resize(n);
      if (n) std::memcpy(v.data(), buf_.data() + pos_, n * sizeof(T));
      pos_ += n * sizeof(T);
    } else {
      need_elements(n);  // each element takes at least 8 bytes: a count cannot make us allocate more
      v.resize(n);
      for (auto& x : v) get(x);
    }
  }
  void get(std::string& s) {
    std::uint64_t n = 0;
    get(n);
    need(n);
    s.assign(buf_.data() + pos_, n);
    pos_ += n;
  }
  template <class V>
  void get(std::map<std::string, V>& m) {
    std::uint64_t n = 0;
    get(n);
    need_elements(n);
    m.clear();
    for (std::uint64_t i = 0; i < n; ++i) {
      std::string k;
      get(k);
      get(m[k]);
    }
  }
  void tag(const char* name) {
    std::string t;
    get(t);
    if (t != name) throw InputError(origin_ + ": checkpoint is damaged or from another version (expected section '" + name + "')");
  }
  template <class T>
  void io(T& v) { get(v); }
  bool at_end() const { return pos_ == buf_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > buf_.size() - pos_) throw InputError(origin_ + ": checkpoint is truncated or damaged");
  }
  void need_elements(std::uint64_t n) const {
    if (n > (buf_.size() - pos_) / 8) throw InputError(origin_ + ": checkpoint is truncated or damaged");
  }
  std::string buf_, origin_;
  std::size_t pos_ = 0;
};

}  // namespace nlgran
