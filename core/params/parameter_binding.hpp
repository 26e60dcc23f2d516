// A ParameterSchema whose entries are bound to the members they fill. Each parameter is
// declared once, with its name, default, range, unit, meaning and the member it sets: the
// schema validates user JSON and fills defaults, `describe` and the JSON Schema print it,
// assign() copies the resolved values into the members, and to_json() writes them back as the
// resolved record. A default therefore lives in one place, and nothing reads a parameter back
// by string.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/params/name_table.hpp"
#include "core/params/parameter_schema.hpp"
#include "core/types.hpp"

namespace ctrlbench {

namespace parameter_binding_detail {

/// A resolved number list into a std::vector<double> or an Eigen vector of matching length.
template <class List>
void assign_list(const nlohmann::json& value, List& member) {
  const auto values = value.get<std::vector<double>>();
  if constexpr (std::is_same_v<List, std::vector<double>>) {
    member = values;
  } else {
    member = Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
  }
}

template <class List>
nlohmann::json list_json(const List& member) {
  if constexpr (std::is_same_v<List, std::vector<double>>) {
    return member;
  } else {
    return std::vector<double>(member.data(), member.data() + member.size());
  }
}

}  // namespace parameter_binding_detail

/// \brief The parameters of one component (or one settings object), bound to the members of
/// `Target` they fill. Declare it once, as a function-local static, and return its schema() from
/// the component's schema(); configure() then calls assign() on the resolved parameters.
template <class Target>
class ParameterBinding {
 public:
  /// Sets a member from the parameter's resolved value (types already checked).
  using Setter = std::function<void(const nlohmann::json& value, Target& target)>;
  /// The member's value as the parameter's resolved JSON (the inverse of the setter).
  using Getter = std::function<nlohmann::json(const Target& target)>;

  // The overloads without a default take it from the member's initializer in Target, for a
  // settings struct whose defaults the code that builds it in C++ relies on too.

  ParameterBinding& number(std::string name, double Target::*member, Range range, std::string unit,
                           std::string description) {
    return number(std::move(name), member, Target{}.*member, range, std::move(unit),
                  std::move(description));
  }

  template <class Integer>
  ParameterBinding& integer(std::string name, Integer Target::*member, Range range,
                            std::string description) {
    return integer(std::move(name), member, static_cast<long long>(Target{}.*member), range,
                   std::move(description));
  }

  template <class Enum, std::size_t N>
  ParameterBinding& choice(std::string name, Enum Target::*member, const NameTable<Enum, N>& names,
                           std::string description) {
    return choice(std::move(name), member, names, Target{}.*member, std::move(description));
  }

  ParameterBinding& number(std::string name, double Target::*member, double default_value,
                           Range range, std::string unit, std::string description) {
    schema_.number(name, default_value, range, std::move(unit), std::move(description));
    return bind_member(std::move(name), member);
  }

  /// A number in a struct member of Target (target.*outer.*member): for gains that a helper
  /// takes as one struct, declared in the order users see them.
  template <class Outer>
  ParameterBinding& number(std::string name, Outer Target::*outer, double Outer::*member,
                           double default_value, Range range, std::string unit,
                           std::string description) {
    schema_.number(name, default_value, range, std::move(unit), std::move(description));
    return bind(
        std::move(name),
        [outer, member](const nlohmann::json& v, Target& t) {
          (t.*outer).*member = v.get<double>();
        },
        [outer, member](const Target& t) { return nlohmann::json((t.*outer).*member); });
  }

  template <class Integer>
  ParameterBinding& integer(std::string name, Integer Target::*member, long long default_value,
                            Range range, std::string description) {
    static_assert(std::is_integral_v<Integer>, "integer parameters fill integral members");
    schema_.integer(name, default_value, range, std::move(description));
    return bind_member(std::move(name), member);
  }

  ParameterBinding& boolean(std::string name, bool Target::*member, bool default_value,
                            std::string description) {
    schema_.boolean(name, default_value, std::move(description));
    return bind_member(std::move(name), member);
  }

  /// A free string; a null default makes it required.
  ParameterBinding& text(std::string name, std::string Target::*member,
                         nlohmann::json default_value, std::string description) {
    schema_.text(name, std::move(default_value), std::move(description));
    return bind_member(std::move(name), member);
  }

  /// One of an enum's names; the table is the enum's one declaration of its spellings.
  template <class Enum, std::size_t N>
  ParameterBinding& choice(std::string name, Enum Target::*member, const NameTable<Enum, N>& names,
                           Enum default_value, std::string description) {
    schema_.choice(name, name_of(names, default_value), names_of(names), std::move(description));
    return bind(
        std::move(name),
        [member, names](const nlohmann::json& v, Target& t) {
          t.*member = *value_named(names, v.get<std::string>());
        },
        [member, names](const Target& t) { return nlohmann::json(name_of(names, t.*member)); });
  }

  /// A number list of fixed length (list_size > 0) or any non-empty length (0).
  template <class List>
  ParameterBinding& number_list(std::string name, List Target::*member,
                                const std::vector<double>& default_value, Range range,
                                std::size_t list_size, std::string unit, std::string description) {
    schema_.number_list(name, default_value, range, list_size, std::move(unit),
                        std::move(description));
    return bind_list(std::move(name), member);
  }

  /// A per-joint list (a single number is repeated for every joint); a null default makes it
  /// required.
  template <class List>
  ParameterBinding& joint_vector(std::string name, List Target::*member,
                                 nlohmann::json default_value, Range range, std::string unit,
                                 std::string description) {
    schema_.joint_vector(name, std::move(default_value), range, std::move(unit),
                         std::move(description));
    return bind_list(std::move(name), member);
  }

  /// A per-joint list that may be absent: absent or null leaves the member empty ("none"), and
  /// an empty member is written back as null.
  template <class List>
  ParameterBinding& optional_joint_vector(std::string name, List Target::*member, Range range,
                                          std::string unit, std::string description) {
    schema_.optional_joint_vector(name, range, std::move(unit), std::move(description));
    return bind(
        std::move(name),
        [member](const nlohmann::json& v, Target& t) {
          if (v.is_null()) {
            t.*member = List();
          } else {
            parameter_binding_detail::assign_list(v, t.*member);
          }
        },
        [member](const Target& t) {
          const List& list = t.*member;
          return list.size() == 0 ? nlohmann::json() : parameter_binding_detail::list_json(list);
        });
  }

  /// A number that may be absent: absent or null leaves the member empty, whose meaning (a
  /// default that depends on other keys, say) the reader supplies; written back as null.
  ParameterBinding& optional_number(std::string name, std::optional<double> Target::*member,
                                    Range range, std::string unit, std::string description) {
    schema_.optional_number(name, range, std::move(unit), std::move(description));
    return bind_optional(std::move(name), member);
  }

  /// A whole number that may be absent: absent or null leaves the member empty; written back as
  /// null.
  template <class Integer>
  ParameterBinding& optional_integer(std::string name, std::optional<Integer> Target::*member,
                                     Range range, std::string description) {
    static_assert(std::is_integral_v<Integer>, "integer parameters fill integral members");
    schema_.optional_integer(name, range, std::move(description));
    return bind_optional(std::move(name), member);
  }

  /// A number the object must give: it has no default.
  ParameterBinding& required_number(std::string name, double Target::*member, Range range,
                                    std::string unit, std::string description) {
    schema_.required_number(name, range, std::move(unit), std::move(description));
    return bind_member(std::move(name), member);
  }

  /// Caps the length of the list declared last.
  ParameterBinding& at_most(std::size_t max_items) {
    schema_.at_most(max_items);
    return *this;
  }

  /// A list of objects, each resolved against `element` and bound through it into one Element.
  template <class Element>
  ParameterBinding& object_list(std::string name, std::vector<Element> Target::*member,
                                nlohmann::json default_value, ParameterBinding<Element> element,
                                std::string description) {
    schema_.object_list(name, std::move(default_value), element.schema(), std::move(description));
    return bind(
        std::move(name),
        [member, element](const nlohmann::json& v, Target& t) {
          auto& list = t.*member;
          list.clear();
          for (const auto& item : v) list.push_back(element.values(item));
        },
        [member, element](const Target& t) {
          nlohmann::json list = nlohmann::json::array();
          for (const Element& item : t.*member) list.push_back(element.to_json(item));
          return list;
        });
  }

  /// Every parameter of `inner`, in its order, filling the member `outer` of Target: a group of
  /// parameters that several components share (plants/link_scaling.hpp).
  template <class Outer>
  ParameterBinding& include(Outer Target::*outer, const ParameterBinding<Outer>& inner) {
    schema_.include(inner.schema_);
    for (const auto& entry : inner.entries_) {
      bind(
          entry.name,
          [outer, set = entry.set](const nlohmann::json& v, Target& t) { set(v, t.*outer); },
          [outer, get = entry.get](const Target& t) { return get(t.*outer); });
    }
    return *this;
  }

  const ParameterSchema& schema() const { return schema_; }

  /// \brief Copies every parameter of `resolved` (the output of schema().resolve()) into its
  /// member of `target`.
  void assign(const nlohmann::json& resolved, Target& target) const {
    for (const Entry& entry : entries_) entry.set(resolved.at(entry.name), target);
  }

  /// \brief A Target with every bound member set from `resolved`.
  Target values(const nlohmann::json& resolved) const {
    Target target{};
    assign(resolved, target);
    return target;
  }

  /// \brief The bound members of `target` as the object resolve() returns for them: the writer
  /// of a resolved record and the reader share this one declaration.
  nlohmann::json to_json(const Target& target) const {
    nlohmann::json out = nlohmann::json::object();
    for (const Entry& entry : entries_) {
      if (!entry.get) throw std::logic_error("parameter without a getter: " + entry.name);
      out[entry.name] = entry.get(target);
    }
    return out;
  }

 private:
  template <class>
  friend class ParameterBinding;  // include() reads the entries of another Target's binding

  struct Entry {
    std::string name;
    Setter set;
    Getter get;
  };

  ParameterBinding& bind(std::string name, Setter setter, Getter getter) {
    entries_.push_back({std::move(name), std::move(setter), std::move(getter)});
    return *this;
  }

  /// An optional member: null empties it, and an empty one is written back as null.
  template <class Value>
  ParameterBinding& bind_optional(std::string name, std::optional<Value> Target::*member) {
    return bind(
        std::move(name),
        [member](const nlohmann::json& v, Target& t) {
          t.*member = v.is_null() ? std::nullopt : std::optional<Value>(v.get<Value>());
        },
        [member](const Target& t) {
          return t.*member ? nlohmann::json(*(t.*member)) : nlohmann::json();
        });
  }

  template <class Value>
  ParameterBinding& bind_member(std::string name, Value Target::*member) {
    return bind(
        std::move(name),
        [member](const nlohmann::json& v, Target& t) { t.*member = v.get<Value>(); },
        [member](const Target& t) { return nlohmann::json(t.*member); });
  }

  template <class List>
  ParameterBinding& bind_list(std::string name, List Target::*member) {
    return bind(
        std::move(name),
        [member](const nlohmann::json& v, Target& t) {
          parameter_binding_detail::assign_list(v, t.*member);
        },
        [member](const Target& t) { return parameter_binding_detail::list_json(t.*member); });
  }

  ParameterSchema schema_;
  std::vector<Entry> entries_;
};

}  // namespace ctrlbench
