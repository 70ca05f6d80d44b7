#pragma once
// The byte form of a simulation's state, for checkpoints (io/checkpoint.hpp). A part of the
// simulator that holds state lists its members once, in `template <class Archive> void
// persist(Archive& a) { a(x, y, z); }`, and the same list writes and reads them: archive_writer
// appends their bytes, archive_reader fills them back and refuses a payload that ends early.
// Plain values (numbers, Eigen's fixed-size vectors and matrices, structs of those) are copied
// as bytes; vectors, optionals and strings as a count and their elements; anything else by its
// own persist. The bytes are those of this machine (byte order, type sizes): a checkpoint is
// read back on the kind of machine and build that wrote it.
#include <pebble/core/error.hpp>

#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace pebble::detail {

/// Selects the constructor of an empty description that a checkpoint is read into.
struct restoring_t {
  explicit restoring_t() = default;
};
inline constexpr restoring_t restoring{};

/// Copied as its bytes: trivially copyable, or (Eigen's fixed-size types, and structs of
/// plain members with default initialisers) trivially destructible with standard layout, so
/// that it holds no pointer to memory of its own.
template <class T>
concept bitwise =
    !std::is_pointer_v<T> &&
    (std::is_trivially_copyable_v<T> ||
     (std::is_trivially_destructible_v<T> && std::is_standard_layout_v<T> && !std::is_empty_v<T>));

template <class T, class Archive>
concept self_persisting = requires(T& t, Archive& a) {
  t.persist(a);
};

class archive_writer {
 public:
  static constexpr bool loading = false;

  template <class... T>
  void operator()(const T&... values) {
    (put(values), ...);
  }
  /// A consistency condition of the state (checked by the reader).
  void require(bool, const char*) noexcept {}

  const std::string& bytes() const noexcept { return bytes_; }

 private:
  void raw(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  void count(std::size_t n) {
    const auto c = static_cast<std::uint64_t>(n);
    raw(&c, sizeof c);
  }
  template <class T>
  void put(const T& value) {
    if constexpr (self_persisting<T, archive_writer>) {
      const_cast<T&>(value).persist(*this);  // persist only reads members when writing
    } else if constexpr (std::is_empty_v<T>) {
    } else if constexpr (bitwise<T>) {
      raw(&value, sizeof value);
    } else {
      put_container(value);
    }
  }
  template <class T>
  void put_container(const std::vector<T>& v) {
    count(v.size());
    if constexpr (bitwise<T>)
      raw(v.data(), sizeof(T) * v.size());
    else
      for (const T& e : v) put(e);
  }
  void put_container(const std::vector<bool>& v) {
    count(v.size());
    for (const bool b : v) put(static_cast<std::uint8_t>(b));
  }
  void put_container(const std::string& s) {
    count(s.size());
    raw(s.data(), s.size());
  }
  template <class T>
  void put_container(const std::optional<T>& o) {
    put(static_cast<std::uint8_t>(o.has_value()));
    if (o) put(*o);
  }

  std::string bytes_;
};

class archive_reader {
 public:
  static constexpr bool loading = true;

  /// Reads from `bytes`; `source` names them in errors (a file's path).
  archive_reader(std::string_view bytes, std::string source)
      : rest_(bytes), source_(std::move(source)) {}

  template <class... T>
  void operator()(T&... values) {
    (get(values), ...);
  }
  /// Refuses the state unless `condition` holds (`what` says what it is).
  void require(bool condition, const char* what) const {
    if (!condition) fail(concat("its state is inconsistent: ", what));
  }
  /// Refuses the state, naming the source.
  [[noreturn]] void fail(const std::string& why) const {
    throw invalid_parameter(concat("checkpoint ", source_, ": ", why));
  }
  bool finished() const noexcept { return rest_.empty(); }

 private:
  void raw(void* data, std::size_t size) {
    if (size > rest_.size()) fail("its payload ends early");
    if (size > 0) std::memcpy(data, rest_.data(), size);
    rest_.remove_prefix(size);
  }
  /// A count of elements of `element_size` bytes each, refused when more than the payload
  /// holds (so that a damaged count cannot ask for memory the file does not have).
  std::size_t count(std::size_t element_size) {
    std::uint64_t c = 0;
    raw(&c, sizeof c);
    if (c > rest_.size() / (element_size == 0 ? 1 : element_size))
      fail(concat("a count of ", c, " elements exceeds what is left of the payload"));
    return static_cast<std::size_t>(c);
  }
  template <class T>
  void get(T& value) {
    if constexpr (self_persisting<T, archive_reader>) {
      value.persist(*this);
    } else if constexpr (std::is_empty_v<T>) {
    } else if constexpr (bitwise<T>) {
      raw(&value, sizeof value);
    } else {
      get_container(value);
    }
  }
  template <class T>
  void get_container(std::vector<T>& v) {
    v.resize(count(bitwise<T> ? sizeof(T) : 1));
    if constexpr (bitwise<T>)
      raw(v.data(), sizeof(T) * v.size());
    else
      for (T& e : v) get(e);
  }
  void get_container(std::vector<bool>& v) {
    v.resize(count(1));
    for (std::size_t k = 0; k < v.size(); ++k) {
      std::uint8_t b = 0;
      get(b);
      v[k] = b != 0;
    }
  }
  void get_container(std::string& s) {
    s.resize(count(1));
    raw(s.data(), s.size());
  }
  template <class T>
  void get_container(std::optional<T>& o) {
    std::uint8_t has = 0;
    get(has);
    if (has) {
      o.emplace();
      get(*o);
    } else {
      o.reset();
    }
  }

  std::string_view rest_;
  std::string source_;
};

/// Writes or reads the object that `shared` holds with the copies made of its owner (an
/// observer's files and accumulators, shared so that the observer stays copyable). Reading
/// fills a new object and then points `shared` at it: reading into a copy of the owner (the
/// trial of io/checkpoint.hpp) never changes what the original holds.
template <class Archive, class T>
void persist_shared(Archive& a, std::shared_ptr<T>& shared) {
  if constexpr (Archive::loading) {
    auto fresh = std::make_shared<T>(*shared);
    a(*fresh);
    shared = std::move(fresh);
  } else {
    a(*shared);
  }
}

}  // namespace pebble::detail
