// A read-only view of one parsed JSON value, the same few questions whichever parser made it, so
// that a schema's reader is written once, as a template on the view, and both parsers follow the
// same rules and word the same messages: NlohmannView here (nlohmann::json: whole-file inputs such
// as --state, and whatever simdjson does not take), SimdjsonView in core/simdjson_view.hpp
// (simdjson's DOM: the JSON Lines batches, parsed at several hundred MB/s a thread).
//
// A view V answers: isObject, isArray, isString, isBool, isNull, isNumber, isInteger (an integer
// literal, signed or unsigned), number() (@pre isNumber), integer() (@pre isInteger; nothing when it
// does not fit a long long), string(), boolean(), members(keys) (@pre isObject: the values of those
// keys, one pass; with a key given twice the last one counts, as in nlohmann), forEach(f)
// (@pre isArray: f(V) for each element, in order), size() (@pre isArray), and dump(): the value as
// nlohmann's dump() writes it, for messages ("got [1,2]").
//
// JsonKey names a key in messages, made only when a message needs it (the readers name every key
// they look up, and most lines have no error). The text is parsed by core/json_text.hpp's
// parseJsonText (nlohmann) or core/simdjson_view.hpp's SimdjsonParser.
#pragma once

#include <array>
#include <climits>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"

namespace ssl {

/// A key as messages name it: a fixed name ("ball.pos"), or a member of an array's element
/// ("robots[3].pos"), whose text is made only by text().
class JsonKey {
 public:
  JsonKey(std::string_view name) : name_(name) {}  // NOLINT: implicit, from every fixed name
  JsonKey(const char* name) : name_(name) {}       // NOLINT
  JsonKey(std::string_view array, std::size_t index, std::string_view member)
      : array_(array), index_(index), name_(member) {}

  std::string text() const {
    if (array_.empty()) return std::string(name_);
    return name_.empty() ? fmt::format("{}[{}]", array_, index_) : fmt::format("{}[{}].{}", array_, index_, name_);
  }

 private:
  std::string_view array_;
  std::size_t index_ = 0;
  std::string_view name_;
};

class NlohmannView {
 public:
  explicit NlohmannView(const nlohmann::json& value) : value_(&value) {}

  bool isObject() const { return value_->is_object(); }
  bool isArray() const { return value_->is_array(); }
  bool isString() const { return value_->is_string(); }
  bool isBool() const { return value_->is_boolean(); }
  bool isNull() const { return value_->is_null(); }
  bool isNumber() const { return value_->is_number(); }
  bool isInteger() const { return value_->is_number_integer(); }
  double number() const { return value_->get<double>(); }
  std::optional<long long> integer() const {
    if (value_->is_number_unsigned()) {
      const auto u = value_->get<unsigned long long>();
      if (u > static_cast<unsigned long long>(LLONG_MAX)) return std::nullopt;
      return static_cast<long long>(u);
    }
    return value_->get<long long>();
  }
  std::string_view string() const { return value_->get_ref<const std::string&>(); }
  bool boolean() const { return value_->get<bool>(); }

  template <std::size_t N>
  std::array<std::optional<NlohmannView>, N> members(const std::array<std::string_view, N>& keys) const {
    std::array<std::optional<NlohmannView>, N> out;
    for (std::size_t k = 0; k < N; ++k) {
      const auto it = value_->find(keys[k]);
      if (it != value_->end()) out[k].emplace(*it);
    }
    return out;
  }
  std::size_t size() const { return value_->size(); }
  template <class F>
  void forEach(F&& f) const {
    for (const nlohmann::json& element : *value_) f(NlohmannView(element));
  }
  std::string dump() const { return value_->dump(); }

 private:
  const nlohmann::json* value_;
};

}  // namespace ssl
