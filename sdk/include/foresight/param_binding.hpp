// ParamBinding: each parameter of a plugin declared once, bound to the member of its options
// struct that holds the value.
//
// Without it a parameter is written three times: a ParamSpec in parameters(), a member with its
// default in the options struct, and a line in configure() that copies the validated value across
// (turning a string into an enum on the way). The three drift apart: a key renamed in one of them,
// a default changed in one place only, a key misspelt in the reader that fails only at run time.
//
// A ParamBinding<Options> holds one entry per parameter: its ParamSpec (name, range or choices,
// unit, doc) and the member it fills. The default is the member's value in a default-constructed
// Options, so the struct's initialiser is the one place a default is written. schema() is what
// parameters() returns; read(params) turns the Params the host validated against that schema into
// an Options; params_of(options) goes the other way (for tests). The reader is made from the
// declaration, so it cannot ask for a key the schema does not have.
//
//   struct Options { double alpha = 0.5; Mode mode = Mode::fast; Vec3 gain = Vec3::Ones(); };
//
//   ParamBinding<Options> declared() {
//     ParamBinding<Options> p;
//     p.add("alpha", &Options::alpha, "position gain").greater_than(0.0).at_most(1.0);
//     p.add("mode", &Options::mode, {{"fast", Mode::fast}, {"exact", Mode::exact}}, "how hard");
//     p.add("gain", &Options::gain, "per-axis gain").at_least(0.0).at_most(10.0);
//     return p;
//   }
//   ParamSchema parameters() const override { return declared().schema(); }
//   void configure(const Params& params, ...) override { options_ = declared().read(params); }
//
// A member's type decides the parameter's type:
//   bool                        bool
//   integral types              integer (the declared range must fit the member's type)
//   float, double               real
//   std::string                 string
//   std::vector<double>         list of reals
//   Vec3                        list of 3 reals
//   std::optional<Vec3>         list of 0 reals (nullopt) or 3
//   any type, given choices     string, one of the choices' names (enums; a bool spelt as words)
//   any type, given parse and format functions (add_parsed): string
// A nested member is named by its path, member(&Options::search, &Search::samples), and a part of
// another binding is taken over with include() (a plugin that shares another's settings).
// The key is the first argument of every declaration and the member the second, so a key that
// differs from its member's name does so in that one line.
//
// Mistakes in a declaration are programming errors and throw std::logic_error, when it is made or
// when schema() runs: a name declared twice, two names bound to one member, a default outside the
// declared range or not among the choices, an integer range the member's type cannot hold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <typeindex>
#include <utility>
#include <vector>

#include "foresight/params.hpp"
#include "foresight/types.hpp"

namespace foresight {

/// The path from an options struct to a nested member: member(&Options::search, &Search::samples).
template <typename... Members>
struct MemberPath {
  std::tuple<Members...> members;
};

template <typename... Members>
MemberPath<Members...> member(Members... members) {
  static_assert(sizeof...(Members) > 0, "member() needs at least one member pointer");
  static_assert((std::is_member_object_pointer_v<Members> && ...),
                "member() takes pointers to data members");
  return {std::make_tuple(members...)};
}

namespace detail {

template <typename Object>
Object& follow(Object& object) {
  return object;
}

template <typename Object, typename Member, typename Class, typename... Rest>
auto& follow(Object& object, Member Class::*member, Rest... rest) {
  return follow(object.*member, rest...);
}

template <typename Object, typename Member, typename Class>
auto& member_of(Object& object, Member Class::*member) {
  return object.*member;
}

template <typename Object, typename... Members>
auto& member_of(Object& object, const MemberPath<Members...>& path) {
  return std::apply(
      [&object](auto... members) -> auto& { return follow(object, members...); }, path.members);
}

template <typename Options, typename Path>
using member_type_t = std::remove_cv_t<std::remove_reference_t<decltype(member_of(
    std::declval<Options&>(), std::declval<const Path&>()))>>;

/// How a member of type T is held as a ParamValue. Not defined for types a parameter cannot bind.
template <typename T, typename Enable = void>
struct BoundValue;

template <>
struct BoundValue<bool> {
  static constexpr ParamType type = ParamType::boolean;
  static ParamValue to_value(bool member) { return member; }
  static void from_value(const ParamValue& value, bool& member) { member = std::get<bool>(value); }
  static void prepare(ParamSpec&) {}
  static std::string declaration_problem(const ParamSpec&) { return {}; }
};

template <typename T>
struct BoundValue<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  static constexpr ParamType type = ParamType::integer;
  static ParamValue to_value(T member) {
    if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(std::int64_t))
      if (member > static_cast<T>(std::numeric_limits<std::int64_t>::max()))
        throw std::logic_error("ParamBinding: an integer member's value exceeds 64-bit range");
    return static_cast<std::int64_t>(member);
  }
  static void from_value(const ParamValue& value, T& member) {
    member = static_cast<T>(std::get<std::int64_t>(value));
  }
  static void prepare(ParamSpec&) {}
  /// The values the range allows must all fit in T (a 64-bit value always fits an int64 member).
  static std::string declaration_problem(const ParamSpec& spec) {
    constexpr bool wide = sizeof(T) >= sizeof(std::int64_t);
    const bool low_fits = (wide && std::is_signed_v<T>) ||
                          spec.minimum >= static_cast<double>(std::numeric_limits<T>::min());
    const bool high_fits =
        wide || spec.maximum <= static_cast<double>(std::numeric_limits<T>::max());
    if (low_fits && high_fits) return {};
    return "the declared range " + spec.allowed() + " does not fit the member's integer type [" +
           std::to_string(std::numeric_limits<T>::min()) + ", " +
           std::to_string(std::numeric_limits<T>::max()) + "]";
  }
};

template <typename T>
struct BoundValue<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  static constexpr ParamType type = ParamType::real;
  static ParamValue to_value(T member) { return static_cast<double>(member); }
  static void from_value(const ParamValue& value, T& member) {
    member = static_cast<T>(std::get<double>(value));
  }
  static void prepare(ParamSpec&) {}
  static std::string declaration_problem(const ParamSpec&) { return {}; }
};

template <>
struct BoundValue<std::string> {
  static constexpr ParamType type = ParamType::text;
  static ParamValue to_value(const std::string& member) { return member; }
  static void from_value(const ParamValue& value, std::string& member) {
    member = std::get<std::string>(value);
  }
  static void prepare(ParamSpec&) {}
  static std::string declaration_problem(const ParamSpec&) { return {}; }
};

template <>
struct BoundValue<std::vector<double>> {
  static constexpr ParamType type = ParamType::real_list;
  static ParamValue to_value(const std::vector<double>& member) { return member; }
  static void from_value(const ParamValue& value, std::vector<double>& member) {
    member = std::get<std::vector<double>>(value);
  }
  static void prepare(ParamSpec&) {}
  static std::string declaration_problem(const ParamSpec&) { return {}; }
};

inline std::string list_sizes_problem(const ParamSpec& spec, std::vector<std::size_t> required) {
  if (spec.list_sizes == required) return {};
  return "a " + std::string(required.size() == 1 ? "Vec3" : "std::optional<Vec3>") +
         " member needs list sizes " + (required.size() == 1 ? "{3}" : "{0, 3}");
}

template <>
struct BoundValue<Vec3> {
  static constexpr ParamType type = ParamType::real_list;
  static ParamValue to_value(const Vec3& member) {
    return std::vector<double>{member.x(), member.y(), member.z()};
  }
  static void from_value(const ParamValue& value, Vec3& member) {
    const auto& list = std::get<std::vector<double>>(value);
    member = Vec3(list.at(0), list.at(1), list.at(2));
  }
  static void prepare(ParamSpec& spec) { spec.sizes({3}); }
  static std::string declaration_problem(const ParamSpec& spec) {
    return list_sizes_problem(spec, {3});
  }
};

template <>
struct BoundValue<std::optional<Vec3>> {
  static constexpr ParamType type = ParamType::real_list;
  static ParamValue to_value(const std::optional<Vec3>& member) {
    return member ? BoundValue<Vec3>::to_value(*member) : ParamValue(std::vector<double>{});
  }
  static void from_value(const ParamValue& value, std::optional<Vec3>& member) {
    if (std::get<std::vector<double>>(value).empty()) {
      member.reset();
      return;
    }
    Vec3 v;
    BoundValue<Vec3>::from_value(value, v);
    member = v;
  }
  static void prepare(ParamSpec& spec) { spec.sizes({0, 3}); }
  static std::string declaration_problem(const ParamSpec& spec) {
    return list_sizes_problem(spec, {0, 3});
  }
};

template <typename T, typename = void>
struct is_bindable : std::false_type {};
template <typename T>
struct is_bindable<T, std::void_t<decltype(BoundValue<T>::type)>> : std::true_type {};

}  // namespace detail

template <typename Options>
class ParamBinding {
 public:
  /// Defaults are taken from `defaults`, normally a default-constructed Options.
  explicit ParamBinding(Options defaults = Options()) : defaults_(std::move(defaults)) {}

  /// Binds `name` to the member at `path` (a member pointer, or member(...) for a nested one);
  /// the parameter's type follows from the member's. Returns the entry's ParamSpec, to chain its
  /// range and unit (the reference is valid while the binding lives).
  template <typename Path>
  ParamSpec& add(std::string name, Path path, std::string doc) {
    using T = detail::member_type_t<Options, Path>;
    static_assert(!std::is_enum_v<T>,
                  "an enum member is bound with its choices: add(name, path, {{\"a\", E::a}, ...}, "
                  "doc)");
    static_assert(detail::is_bindable<T>::value,
                  "a parameter binds bool, an integral or floating type, std::string, "
                  "std::vector<double>, Vec3 or std::optional<Vec3>; other types need choices or "
                  "add_parsed()");
    using Value = detail::BoundValue<T>;
    ParamSpec spec =
        ParamSpec::of_type(std::move(name), Value::type,
                           Value::to_value(detail::member_of(defaults_, path)), std::move(doc));
    Value::prepare(spec);
    Entry entry;
    entry.spec = std::move(spec);
    entry.read = [path](const ParamValue& value, Options& options) {
      Value::from_value(value, detail::member_of(options, path));
    };
    entry.value_of = [path](const Options& options) {
      return Value::to_value(detail::member_of(options, path));
    };
    entry.declaration_problem = &Value::declaration_problem;
    return push(std::move(entry), path, typeid(T));
  }

  /// Binds `name` to the member at `path` through named choices: the parameter is a string, one
  /// of the names, and the member takes the value paired with it. The member's default must be
  /// one of the values.
  template <typename Path>
  ParamSpec& add(std::string name, Path path,
                 std::vector<std::pair<std::string, detail::member_type_t<Options, Path>>> choices,
                 std::string doc) {
    using T = detail::member_type_t<Options, Path>;
    auto shared = std::make_shared<const decltype(choices)>(std::move(choices));
    const auto name_of = [shared, name](const T& value) -> std::string {
      for (const auto& [choice, choice_value] : *shared)
        if (choice_value == value) return choice;
      throw std::logic_error("ParamBinding: the value of '" + name +
                             "' is none of its declared choices");
    };
    std::vector<std::string> names;
    for (const auto& choice : *shared) names.push_back(choice.first);
    ParamSpec spec = ParamSpec::of_type(
        name, ParamType::text, name_of(detail::member_of(defaults_, path)), std::move(doc));
    spec.one_of(std::move(names));
    Entry entry;
    entry.spec = std::move(spec);
    entry.read = [path, shared, name](const ParamValue& value, Options& options) {
      const std::string& text = std::get<std::string>(value);
      for (const auto& [choice, choice_value] : *shared)
        if (choice == text) {
          detail::member_of(options, path) = choice_value;
          return;
        }
      throw std::logic_error("ParamBinding: '" + text + "' is not a choice of '" + name + "'");
    };
    entry.value_of = [path, name_of](const Options& options) {
      return ParamValue(name_of(detail::member_of(options, path)));
    };
    return push(std::move(entry), path, typeid(T));
  }

  /// Binds `name` to the member at `path` through a text form: `parse` (std::string -> member
  /// type; it may throw ConfigurationError for text it refuses) reads the value, `format` (member
  /// type -> std::string) writes the default and params_of().
  template <typename Path, typename Parse, typename Format>
  ParamSpec& add_parsed(std::string name, Path path, Parse parse, Format format, std::string doc) {
    using T = detail::member_type_t<Options, Path>;
    static_assert(std::is_convertible_v<std::invoke_result_t<Parse, const std::string&>, T>,
                  "parse must turn a std::string into the member's type");
    static_assert(std::is_convertible_v<std::invoke_result_t<Format, const T&>, std::string>,
                  "format must turn the member's type into a std::string");
    ParamSpec spec =
        ParamSpec::of_type(std::move(name), ParamType::text,
                           std::string(format(detail::member_of(defaults_, path))), std::move(doc));
    Entry entry;
    entry.spec = std::move(spec);
    entry.read = [path, parse](const ParamValue& value, Options& options) {
      detail::member_of(options, path) = parse(std::get<std::string>(value));
    };
    entry.value_of = [path, format](const Options& options) {
      return ParamValue(std::string(format(detail::member_of(options, path))));
    };
    return push(std::move(entry), path, typeid(T));
  }

  /// Takes over the parameters `names` (all, when empty) of `inner`, a binding of the member at
  /// `path`, in the order given: same specs, with defaults from this binding's defaults.
  template <typename Inner, typename Path>
  void include(const ParamBinding<Inner>& inner, Path path,
               const std::vector<std::string>& names = {}) {
    static_assert(std::is_same_v<detail::member_type_t<Options, Path>, Inner>,
                  "include(): the path must lead to a member of the inner binding's type");
    std::vector<const typename ParamBinding<Inner>::Entry*> taken;
    if (names.empty())
      for (const auto& entry : inner.entries_) taken.push_back(&entry);
    for (const std::string& name : names) {
      const auto* entry = inner.find(name);
      if (entry == nullptr)
        throw std::logic_error("ParamBinding: include() of '" + name +
                               "', which the inner binding does not declare");
      taken.push_back(entry);
    }
    const std::ptrdiff_t base = offset_of(path);
    for (const auto* inner_entry : taken) {
      Entry entry;
      entry.spec = inner_entry->spec;
      entry.read = [path, read = inner_entry->read](const ParamValue& value, Options& options) {
        read(value, detail::member_of(options, path));
      };
      entry.value_of = [path, value_of = inner_entry->value_of](const Options& options) {
        return value_of(detail::member_of(options, path));
      };
      if (!entry.spec.is_required()) entry.spec.default_value = entry.value_of(defaults_);
      entry.declaration_problem = inner_entry->declaration_problem;
      entry.offset = base + inner_entry->offset;
      entry.member_type = inner_entry->member_type;
      push_entry(std::move(entry));
    }
  }

  /// The parameters, in declaration order. Throws std::logic_error for a declaration that is
  /// wrong (see the top of this header).
  ParamSchema schema() const {
    ParamSchema schema;
    for (const Entry& entry : entries_) {
      const ParamSpec& spec = entry.spec;
      if (entry.declaration_problem)
        if (const std::string problem = entry.declaration_problem(spec); !problem.empty())
          throw std::logic_error("ParamBinding: '" + spec.name + "': " + problem);
      if (!spec.is_required())
        if (const std::string problem = spec.problem_with(*spec.default_value); !problem.empty())
          throw std::logic_error("ParamBinding: the default of '" + spec.name +
                                 "' is not allowed by its own declaration: " + problem);
      schema.add(spec);
    }
    return schema;
  }

  /// `params`, resolved against schema() (as the host does before configure()), as an Options:
  /// every declared member set from its parameter, every other member at its default. A value
  /// missing or not allowed by its spec is a programming error (std::logic_error); a parse
  /// function of add_parsed() may throw ConfigurationError.
  Options read(const Params& params) const {
    Options options = defaults_;
    for (const Entry& entry : entries_) {
      const auto found = params.values().find(entry.spec.name);
      if (found == params.values().end())
        throw std::logic_error("ParamBinding: no value for '" + entry.spec.name +
                               "' (resolve the Params against this binding's schema first)");
      if (const std::string problem = entry.spec.problem_with(found->second); !problem.empty())
        throw std::logic_error("ParamBinding: '" + entry.spec.name +
                               "' was not validated against its schema: " + problem);
      entry.read(found->second, options);
    }
    return options;
  }

  /// The parameter values that read() turns into `options` (for the declared members).
  Params params_of(const Options& options) const {
    Params params;
    for (const Entry& entry : entries_) params.set(entry.spec.name, entry.value_of(options));
    return params;
  }

  const Options& defaults() const { return defaults_; }

 private:
  template <typename>
  friend class ParamBinding;

  struct Entry {
    ParamSpec spec;
    std::function<void(const ParamValue&, Options&)> read;
    std::function<ParamValue(const Options&)> value_of;
    std::function<std::string(const ParamSpec&)> declaration_problem;
    std::ptrdiff_t offset = 0;  ///< of the member within Options: two entries may not share one
    std::type_index member_type = typeid(void);
  };

  template <typename Path>
  std::ptrdiff_t offset_of(const Path& path) const {
    const auto* member =
        reinterpret_cast<const char*>(std::addressof(detail::member_of(defaults_, path)));
    return member - reinterpret_cast<const char*>(std::addressof(defaults_));
  }

  template <typename Path>
  ParamSpec& push(Entry entry, const Path& path, std::type_index type) {
    entry.offset = offset_of(path);
    entry.member_type = type;
    return push_entry(std::move(entry));
  }

  ParamSpec& push_entry(Entry entry) {
    if (find(entry.spec.name) != nullptr)
      throw std::logic_error("ParamBinding: '" + entry.spec.name + "' declared twice");
    for (const Entry& other : entries_)
      if (other.offset == entry.offset && other.member_type == entry.member_type)
        throw std::logic_error("ParamBinding: '" + entry.spec.name + "' and '" + other.spec.name +
                               "' are bound to the same member");
    entries_.push_back(std::move(entry));
    return entries_.back().spec;
  }

  const Entry* find(const std::string& name) const {
    for (const Entry& entry : entries_)
      if (entry.spec.name == name) return &entry;
    return nullptr;
  }

  Options defaults_;
  std::deque<Entry> entries_;  ///< a deque, so that add()'s returned reference stays valid
};

}  // namespace foresight
