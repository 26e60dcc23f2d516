#include "core/json/json_shape.hpp"

#include <fmt/format.h>

#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

struct JsonShape::Node {
  Kind kind = Kind::kAny;
  bool nullable = false;
  std::vector<Member> members;          // kObject
  std::shared_ptr<const Node> element;  // kMap, kArray
};

JsonShape JsonShape::make(Kind kind) {
  auto node = std::make_shared<Node>();
  node->kind = kind;
  return JsonShape(std::move(node));
}

JsonShape JsonShape::any() { return make(Kind::kAny); }
JsonShape JsonShape::number() { return make(Kind::kNumber); }
JsonShape JsonShape::count() { return make(Kind::kCount); }
JsonShape JsonShape::boolean() { return make(Kind::kBoolean); }
JsonShape JsonShape::string() { return make(Kind::kString); }

JsonShape JsonShape::object(std::vector<Member> members) {
  auto node = std::make_shared<Node>();
  node->kind = Kind::kObject;
  node->members = std::move(members);
  return JsonShape(std::move(node));
}

JsonShape JsonShape::map_of(JsonShape value) {
  auto node = std::make_shared<Node>();
  node->kind = Kind::kMap;
  node->element = std::move(value.node_);
  return JsonShape(std::move(node));
}

JsonShape JsonShape::array_of(JsonShape element) {
  auto node = std::make_shared<Node>();
  node->kind = Kind::kArray;
  node->element = std::move(element.node_);
  return JsonShape(std::move(node));
}

JsonShape JsonShape::or_null() const {
  auto node = std::make_shared<Node>(*node_);
  node->nullable = true;
  return JsonShape(std::move(node));
}

std::string JsonShape::describe() const {
  std::string text;
  switch (node_->kind) {
    case Kind::kAny:
      return "any value";
    case Kind::kNumber:
      text = "number";
      break;
    case Kind::kCount:
      text = "integer >= 0";
      break;
    case Kind::kBoolean:
      text = "boolean";
      break;
    case Kind::kString:
      text = "string";
      break;
    case Kind::kObject:
      text = "object";
      break;
    case Kind::kMap:
      text = "object of " + JsonShape(node_->element).describe();
      break;
    case Kind::kArray:
      text = "array of " + JsonShape(node_->element).describe();
      break;
  }
  return node_->nullable ? text + " or null" : text;
}

namespace {

bool is_count(const Json& value) {
  if (value.is_number_unsigned()) return true;
  if (value.is_number_integer()) return value.get<long long>() >= 0;
  return false;
}

}  // namespace

std::optional<ShapeProblem> JsonShape::check(const Json& value, const std::string& path) const {
  const Node& node = *node_;
  if (node.kind == Kind::kAny || (node.nullable && value.is_null())) return std::nullopt;
  const auto wrong_type = [&]() {
    // A number that is not a count is shown, so "-1" and "1.5" say why they are refused.
    const bool show_value = node.kind == Kind::kCount && value.is_number();
    return ShapeProblem{path, fmt::format("expected {}, got {}", describe(),
                                          show_value ? value.dump() : json_type_name(value))};
  };
  switch (node.kind) {
    case Kind::kAny:
      return std::nullopt;
    case Kind::kNumber:
      if (!value.is_number()) return wrong_type();
      return std::nullopt;
    case Kind::kCount:
      if (!is_count(value)) return wrong_type();
      return std::nullopt;
    case Kind::kBoolean:
      if (!value.is_boolean()) return wrong_type();
      return std::nullopt;
    case Kind::kString:
      if (!value.is_string()) return wrong_type();
      return std::nullopt;
    case Kind::kObject:
      if (!value.is_object()) return wrong_type();
      for (const Member& member : node.members) {
        const auto found = value.find(member.name);
        if (found == value.end()) {
          if (!member.required) continue;
          return ShapeProblem{member_path(path, member.name),
                              fmt::format("missing; expected {}", member.shape.describe())};
        }
        if (auto problem = member.shape.check(*found, member_path(path, member.name))) {
          return problem;
        }
      }
      return std::nullopt;
    case Kind::kMap:
      if (!value.is_object()) return wrong_type();
      for (const auto& [key, element] : value.items()) {
        // A key is the file's text: a long one is cut in the path the message echoes.
        const std::string shown = key.size() <= 64 ? key : printable_excerpt(key);
        if (auto problem = JsonShape(node.element).check(element, member_path(path, shown))) {
          return problem;
        }
      }
      return std::nullopt;
    case Kind::kArray:
      if (!value.is_array()) return wrong_type();
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (auto problem = JsonShape(node.element).check(value[i], element_path(path, i))) {
          return problem;
        }
      }
      return std::nullopt;
  }
  return std::nullopt;
}

JsonShape::Member required_member(std::string name, JsonShape shape) {
  return {std::move(name), std::move(shape), true};
}

JsonShape::Member optional_member(std::string name, JsonShape shape) {
  return {std::move(name), std::move(shape), false};
}

}  // namespace ctrlbench
