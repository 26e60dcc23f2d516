// A ParameterSchema whose entries are bound to the members they fill. Each parameter is
// declared once, with its name, default, range, unit, meaning and the member it sets: the
// schema validates user JSON and fills defaults, `describe` and the JSON Schema print it, and
// assign() copies the resolved values into the members. A default therefore lives in one place,
// and no component reads its parameters back by string.
#pragma once

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/name_table.hpp"
#include "core/io/parameter_schema.hpp"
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

}  // namespace parameter_binding_detail

/// \brief The parameters of one component (or one settings object), bound to the members of
/// `Target` they fill. Declare it once, as a function-local static, and return its schema() from
/// the component's schema(); configure() then calls assign() on the resolved parameters.
template <class Target>
class ParameterBinding {
 public:
  /// Sets a member from the parameter's resolved value (types already checked).
  using Setter = std::function<void(const nlohmann::json& value, Target& target)>;

  ParameterBinding& number(std::string name, double Target::*member, double default_value,
                           Range range, std::string unit, std::string description) {
    schema_.number(name, default_value, range, std::move(unit), std::move(description));
    return bind(std::move(name),
                [member](const nlohmann::json& v, Target& t) { t.*member = v.get<double>(); });
  }

  /// A number in a struct member of Target (target.*outer.*member): for gains that a helper
  /// takes as one struct, declared in the order users see them.
  template <class Outer>
  ParameterBinding& number(std::string name, Outer Target::*outer, double Outer::*member,
                           double default_value, Range range, std::string unit,
                           std::string description) {
    schema_.number(name, default_value, range, std::move(unit), std::move(description));
    return bind(std::move(name), [outer, member](const nlohmann::json& v, Target& t) {
      (t.*outer).*member = v.get<double>();
    });
  }

  template <class Integer>
  ParameterBinding& integer(std::string name, Integer Target::*member, long long default_value,
                            Range range, std::string description) {
    static_assert(std::is_integral_v<Integer>, "integer parameters fill integral members");
    schema_.integer(name, default_value, range, std::move(description));
    return bind(std::move(name),
                [member](const nlohmann::json& v, Target& t) { t.*member = v.get<Integer>(); });
  }

  ParameterBinding& boolean(std::string name, bool Target::*member, bool default_value,
                            std::string description) {
    schema_.boolean(name, default_value, std::move(description));
    return bind(std::move(name),
                [member](const nlohmann::json& v, Target& t) { t.*member = v.get<bool>(); });
  }

  /// A free string; a null default makes it required.
  ParameterBinding& text(std::string name, std::string Target::*member,
                         nlohmann::json default_value, std::string description) {
    schema_.text(name, std::move(default_value), std::move(description));
    return bind(std::move(name),
                [member](const nlohmann::json& v, Target& t) { t.*member = v.get<std::string>(); });
  }

  /// One of an enum's names; the table is the enum's one declaration of its spellings.
  template <class Enum, std::size_t N>
  ParameterBinding& choice(std::string name, Enum Target::*member, const NameTable<Enum, N>& names,
                           Enum default_value, std::string description) {
    schema_.choice(name, name_of(names, default_value), names_of(names), std::move(description));
    return bind(std::move(name), [member, names](const nlohmann::json& v, Target& t) {
      t.*member = *value_named(names, v.get<std::string>());
    });
  }

  /// A number list of fixed length (list_size > 0) or any non-empty length (0).
  template <class List>
  ParameterBinding& number_list(std::string name, List Target::*member,
                                const std::vector<double>& default_value, Range range,
                                std::size_t list_size, std::string unit, std::string description) {
    schema_.number_list(name, default_value, range, list_size, std::move(unit),
                        std::move(description));
    return bind(std::move(name), [member](const nlohmann::json& v, Target& t) {
      parameter_binding_detail::assign_list(v, t.*member);
    });
  }

  /// A per-joint list (a single number is repeated for every joint); a null default makes it
  /// required.
  template <class List>
  ParameterBinding& joint_vector(std::string name, List Target::*member,
                                 nlohmann::json default_value, Range range, std::string unit,
                                 std::string description) {
    schema_.joint_vector(name, std::move(default_value), range, std::move(unit),
                         std::move(description));
    return bind(std::move(name), [member](const nlohmann::json& v, Target& t) {
      parameter_binding_detail::assign_list(v, t.*member);
    });
  }

  /// A list of objects, each resolved against `element` and bound through it into one Element.
  template <class Element>
  ParameterBinding& object_list(std::string name, std::vector<Element> Target::*member,
                                nlohmann::json default_value, ParameterBinding<Element> element,
                                std::string description) {
    schema_.object_list(name, std::move(default_value), element.schema(), std::move(description));
    return bind(std::move(name),
                [member, element = std::move(element)](const nlohmann::json& v, Target& t) {
                  auto& list = t.*member;
                  list.clear();
                  for (const auto& item : v) list.push_back(element.values(item));
                });
  }

  /// Every parameter of `inner`, in its order, filling the member `outer` of Target: a group of
  /// parameters that several components share (plants/link_scaling.hpp).
  template <class Outer>
  ParameterBinding& include(Outer Target::*outer, const ParameterBinding<Outer>& inner) {
    schema_.include(inner.schema_);
    for (const auto& [name, setter] : inner.setters_) {
      bind(name, [outer, inner_setter = setter](const nlohmann::json& v, Target& t) {
        inner_setter(v, t.*outer);
      });
    }
    return *this;
  }

  const ParameterSchema& schema() const { return schema_; }

  /// \brief Copies every parameter of `resolved` (the output of schema().resolve()) into its
  /// member of `target`.
  void assign(const nlohmann::json& resolved, Target& target) const {
    for (const auto& [name, setter] : setters_) setter(resolved.at(name), target);
  }

  /// \brief A Target with every bound member set from `resolved`.
  Target values(const nlohmann::json& resolved) const {
    Target target{};
    assign(resolved, target);
    return target;
  }

 private:
  template <class>
  friend class ParameterBinding;  // include() reads the bound parts of another Target's binding

  ParameterBinding& bind(std::string name, Setter setter) {
    setters_.emplace_back(std::move(name), std::move(setter));
    return *this;
  }

  ParameterSchema schema_;
  std::vector<std::pair<std::string, Setter>> setters_;
};

}  // namespace ctrlbench
