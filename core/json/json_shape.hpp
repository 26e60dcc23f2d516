// The shape of a JSON document a command reads back (types, members, element shapes), declared as
// data once and checked before any code looks inside: a file edited by hand then gets
// "FILE:LINE: JSON.PATH: problem" instead of an exception from deep inside a reader.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

struct ShapeProblem {
  std::string path;    ///< JSON path of the value at fault ("runs[0].metrics.settling_time")
  std::string detail;  ///< "expected an array, got number"
};

class JsonShape {
 public:
  struct Member;

  static JsonShape any();
  static JsonShape number();
  /// An integer >= 0 (a count, an index).
  static JsonShape count();
  static JsonShape boolean();
  static JsonShape string();
  /// An object with these members; members not named are allowed and not looked at.
  static JsonShape object(std::vector<Member> members);
  /// An object whose every member has the shape `value` (a map keyed by name).
  static JsonShape map_of(JsonShape value);
  static JsonShape array_of(JsonShape element);

  /// This shape or null.
  JsonShape or_null() const;

  /// \brief The first place where `value` (at `path`) departs from the shape, or nothing.
  std::optional<ShapeProblem> check(const nlohmann::json& value, const std::string& path) const;

  /// The shape in words, for messages: "number", "array of object", "string or null".
  std::string describe() const;

 private:
  enum class Kind { kAny, kNumber, kCount, kBoolean, kString, kObject, kMap, kArray };
  struct Node;
  explicit JsonShape(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  static JsonShape make(Kind kind);

  std::shared_ptr<const Node> node_;
};

struct JsonShape::Member {
  std::string name;
  JsonShape shape;
  bool required = false;
};

/// A member that must be there.
JsonShape::Member required_member(std::string name, JsonShape shape);
/// A member that may be absent; when there, it has `shape`.
JsonShape::Member optional_member(std::string name, JsonShape shape);

}  // namespace ctrlbench
