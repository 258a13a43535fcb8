#pragma once
// The state of a run as bytes, for checkpoints (docs/outputs.md, "Checkpoints and --resume"):
// StateWriter appends values to a byte string, StateReader takes them back in the same order.
// Both are called the same way, archive(a)(b)(c), so that a class lists the members it saves
// once, in one template member
//
//   template <class Archive> void persist_run_state(Archive& archive) { archive(x_)(v_); }
//
// that serves both directions (Archive::reads tells them apart where a restore must do more).
// A type without that member may be given a free function persist(Archive&, T&), found by
// argument-dependent lookup. Numbers are stored as their bytes in the machine's order (a
// checkpoint is read back by the machine and build that wrote it), so doubles come back bit for
// bit; trivially copyable structs likewise, whole.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace filosim {

namespace state_archive_detail {

template <class T>
struct is_std_vector : std::false_type {};
template <class T, class A>
struct is_std_vector<std::vector<T, A>> : std::true_type {};
template <class T>
struct is_map : std::false_type {};
template <class K, class V, class C, class A>
struct is_map<std::map<K, V, C, A>> : std::true_type {};
template <class K, class V, class H, class E, class A>
struct is_map<std::unordered_map<K, V, H, E, A>> : std::true_type {};
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_pair : std::false_type {};
template <class A, class B>
struct is_pair<std::pair<A, B>> : std::true_type {};
template <class T>
struct is_quaternion : std::false_type {};
template <class S, int O>
struct is_quaternion<Eigen::Quaternion<S, O>> : std::true_type {};

template <class T>
constexpr bool is_eigen_matrix = std::is_base_of_v<Eigen::PlainObjectBase<T>, T>;

template <class T, class Archive>
concept has_persist_member = requires(T& t, Archive& a) {
  t.persist_run_state(a);
};

// Visits one value of any supported type; `Archive` supplies raw(), size() and reads.
template <class Archive, class T>
void visit(Archive& a, T& value) {
  using U = std::remove_const_t<T>;
  U& v = const_cast<U&>(value);  // the writer only reads: one visit serves both directions
  if constexpr (is_eigen_matrix<U>) {
    Eigen::Index rows = v.rows(), cols = v.cols();
    a.raw(&rows, 1);
    a.raw(&cols, 1);
    if constexpr (Archive::reads) v.resize(rows, cols);
    a.raw(v.data(), static_cast<std::size_t>(v.size()));
  } else if constexpr (is_quaternion<U>::value) {
    a.raw(v.coeffs().data(), 4);
  } else if constexpr (std::is_same_v<U, std::string>) {
    std::size_t n = a.size(v.size());
    if constexpr (Archive::reads) v.resize(n);
    a.raw(v.data(), n);
  } else if constexpr (is_std_vector<U>::value) {
    const std::size_t n = a.size(v.size());
    if constexpr (Archive::reads) v.resize(n);
    if constexpr (std::is_arithmetic_v<typename U::value_type> &&
                  !std::is_same_v<typename U::value_type, bool>) {
      a.raw(v.data(), n);
    } else {
      for (auto& e : v) visit(a, e);
    }
  } else if constexpr (is_map<U>::value) {
    const std::size_t n = a.size(v.size());
    if constexpr (Archive::reads) {
      v.clear();
      for (std::size_t i = 0; i < n; ++i) {
        std::pair<typename U::key_type, typename U::mapped_type> e;
        visit(a, e.first);
        visit(a, e.second);
        v.insert(std::move(e));
      }
    } else {
      for (auto& [key, mapped] : v) {
        visit(a, key);
        visit(a, mapped);
      }
    }
  } else if constexpr (is_optional<U>::value) {
    bool present = v.has_value();
    a.raw(&present, 1);
    if constexpr (Archive::reads) {
      if (present)
        v.emplace();
      else
        v.reset();
    }
    if (present) visit(a, *v);
  } else if constexpr (is_pair<U>::value) {
    visit(a, v.first);
    visit(a, v.second);
  } else if constexpr (has_persist_member<U, Archive>) {
    v.persist_run_state(a);
  } else if constexpr (std::is_trivially_copyable_v<U> && !std::is_class_v<U>) {
    a.raw(&v, 1);
  } else if constexpr (requires { persist(a, v); }) {
    persist(a, v);
  } else {
    static_assert(std::is_trivially_copyable_v<U>, "no way to save this type");
    a.raw(&v, 1);
  }
}

}  // namespace state_archive_detail

class StateWriter {
 public:
  static constexpr bool reads = false;

  template <class T>
  StateWriter& operator()(const T& value) {
    state_archive_detail::visit(*this, value);
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

  // The primitives visit() uses.
  template <class T>
  void raw(const T* data, std::size_t count) {
    bytes_.append(reinterpret_cast<const char*>(data), count * sizeof(T));
  }
  std::size_t size(std::size_t n) {
    const std::uint64_t stored = n;
    raw(&stored, 1);
    return n;
  }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  static constexpr bool reads = true;

  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}

  template <class T>
  StateReader& operator()(T& value) {
    state_archive_detail::visit(*this, value);
    return *this;
  }
  /// Whether every byte has been read.
  bool at_end() const { return bytes_.empty(); }

  // The primitives visit() uses; std::runtime_error if the bytes end first.
  template <class T>
  void raw(T* data, std::size_t count) {
    const std::size_t n = count * sizeof(T);
    if (n > bytes_.size()) throw std::runtime_error("the saved state ends early");
    if (n > 0) std::memcpy(static_cast<void*>(data), bytes_.data(), n);
    bytes_.remove_prefix(n);
  }
  std::size_t size(std::size_t) {
    std::uint64_t stored = 0;
    raw(&stored, 1);
    // Bounds a damaged count before anything is allocated for it.
    if (stored > bytes_.size()) throw std::runtime_error("the saved state is damaged");
    return static_cast<std::size_t>(stored);
  }

 private:
  std::string_view bytes_;
};

}  // namespace filosim
