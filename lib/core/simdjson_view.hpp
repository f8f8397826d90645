// simdjson's DOM through the view of core/json_view.hpp, and SimdjsonParser: the fast way from a
// JSON text to a schema's value, within the bounds of core/json_text.hpp and with its messages for
// text that is not JSON.
//
// Only sources of modules that link simdjson (privately: core, predict) include this header; the
// public headers of the schemas hide simdjson behind their parser classes.
#pragma once

#include <array>
#include <cstddef>
#include <new>
#include <optional>
#include <string>
#include <string_view>

#include <simdjson.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/core/json_view.hpp"

namespace ssl {

class SimdjsonView {
 public:
  explicit SimdjsonView(simdjson::dom::element value) : value_(value) {}

  bool isObject() const { return value_.type() == simdjson::dom::element_type::OBJECT; }
  bool isArray() const { return value_.type() == simdjson::dom::element_type::ARRAY; }
  bool isString() const { return value_.type() == simdjson::dom::element_type::STRING; }
  bool isBool() const { return value_.type() == simdjson::dom::element_type::BOOL; }
  bool isNull() const { return value_.type() == simdjson::dom::element_type::NULL_VALUE; }
  bool isNumber() const { return isInteger() || value_.type() == simdjson::dom::element_type::DOUBLE; }
  bool isInteger() const {
    const auto type = value_.type();
    return type == simdjson::dom::element_type::INT64 || type == simdjson::dom::element_type::UINT64;
  }
  double number() const { return value_.get_double().value_unsafe(); }
  std::optional<long long> integer() const {
    if (value_.type() == simdjson::dom::element_type::UINT64) return std::nullopt;  // > INT64_MAX
    return static_cast<long long>(value_.get_int64().value_unsafe());
  }
  std::string_view string() const { return value_.get_string().value_unsafe(); }
  bool boolean() const { return value_.get_bool().value_unsafe(); }

  template <std::size_t N>
  std::array<std::optional<SimdjsonView>, N> members(const std::array<std::string_view, N>& keys) const {
    std::array<std::optional<SimdjsonView>, N> out;
    const simdjson::dom::object object = value_.get_object().value_unsafe();
    for (const simdjson::dom::key_value_pair field : object) {
      for (std::size_t k = 0; k < N; ++k) {
        if (field.key == keys[k]) {
          out[k].emplace(field.value);  // a later duplicate replaces it, as in nlohmann
          break;
        }
      }
    }
    return out;
  }
  std::size_t size() const { return value_.get_array().value_unsafe().size(); }
  template <class F>
  void forEach(F&& f) const {
    const simdjson::dom::array array = value_.get_array().value_unsafe();
    for (const simdjson::dom::element element : array) f(SimdjsonView(element));
  }
  /// nlohmann's text of the value: simdjson's compact text read back by nlohmann (messages only).
  std::string dump() const { return nlohmann::json::parse(simdjson::minify(value_)).dump(); }

 private:
  simdjson::dom::element value_;
};

/// simdjson's DOM parser within the library's bounds on JSON (kMaxJsonDepth, core/bounds.hpp), its
/// buffers reused from one text to the next: one a thread.
class SimdjsonParser {
 public:
  SimdjsonParser() {
    // The nesting simdjson takes; a deeper text goes to parseJsonText, which refuses it.
    if (parser_.allocate(kInitialBytes, kMaxJsonDepth) != simdjson::SUCCESS) throw std::bad_alloc();
  }

  /// read(view) of `text`'s value. What simdjson does not take is parsed by parseJsonText
  /// (core/json_text.hpp): its message where the text is not JSON or nests too deep, or its value
  /// where simdjson has no room for it (an integer beyond 64 bits), so that the rules and messages
  /// are those of the nlohmann reader. `read` is called with a SimdjsonView or a NlohmannView.
  template <class Read>
  auto read(std::string_view text, std::string_view label, Read&& read) {
    simdjson::dom::element root;
    if (parser_.parse(text.data(), text.size()).get(root) == simdjson::SUCCESS) return read(SimdjsonView(root));
    const nlohmann::json value = parseJsonText(text, label);
    return read(NlohmannView(value));
  }

 private:
  static constexpr std::size_t kInitialBytes = 4096;  // grows to the longest text parsed
  simdjson::dom::parser parser_;
};

}  // namespace ssl
