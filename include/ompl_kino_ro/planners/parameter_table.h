#pragma once
// One table per planner with one row per user-settable parameter: its OMPL name, the member of
// the planner's options struct it sets, its range as OMPL's range suggestion ("lo:step:hi", "0,1"
// for a flag, "" for any value) and a one-paragraph doc. The table is the single source of the
// ranges: the planner declares its OMPL parameters from it (ompl::base::ParamSet), its setters
// check values against it, `ompl_kino_ro params --planner NAME --markdown` prints the table of
// docs/planner.md from it, and a test compares the two. The defaults stay in the options struct.
//
// A value outside its range is rejected with std::invalid_argument naming the parameter, the
// value and the range; an unknown name is rejected with the list of valid names and ranges.
// The table itself does not know OMPL (any planner, tool or test can use it).

#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace ompl_kino_ro::planners {

namespace detail {
/// [lo, hi] of an OMPL range suggestion; false for "" or a list such as "0,1" (no numeric bounds).
bool rangeBounds(const std::string& range, double& lo, double& hi);
/// Parses `text` as a whole into `out`; false on trailing characters or a malformed number.
bool parseValue(const std::string& text, bool& out);
bool parseValue(const std::string& text, int& out);
bool parseValue(const std::string& text, unsigned long& out);
bool parseValue(const std::string& text, double& out);
bool parseValue(const std::string& text, std::string& out);
/// Whether `value` is one of the comma-separated words of `range` ("" accepts every value).
bool inList(const std::string& range, const std::string& value);
std::string formatValue(bool v);
std::string formatValue(int v);
std::string formatValue(unsigned long v);
std::string formatValue(double v);
std::string formatValue(const std::string& v);
}  // namespace detail

template <class Options>
class ParameterTable {
 public:
  /// The options member a parameter sets, as an accessor.
  using Field = std::variant<std::function<bool&(Options&)>, std::function<int&(Options&)>,
                             std::function<unsigned long&(Options&)>, std::function<double&(Options&)>,
                             std::function<std::string&(Options&)>>;

  struct Parameter {
    std::string name;          ///< OMPL parameter name
    Field field;               ///< the options member it sets
    std::string range;         ///< OMPL range suggestion: "lo:step:hi", "0,1" (flag), "a,b" (words) or "" (any)
    std::string doc;           ///< one paragraph: meaning, units, what 0 means
    bool needs_setup = false;  ///< a change invalidates the planner's setup()
    /// Called after the value was set (a preset rewrites the options it covers).
    std::function<void(Options&)> after_set = nullptr;
  };

  /// A row for a member of type T (the accessor's type picks the Field alternative).
  template <class T>
  static Parameter row(std::string name, std::function<T&(Options&)> field, std::string range, std::string doc,
                       bool needs_setup = false, std::function<void(Options&)> after_set = nullptr) {
    return {std::move(name), Field(std::move(field)), std::move(range), std::move(doc),
            needs_setup,     std::move(after_set)};
  }

  ParameterTable(std::string owner, std::vector<Parameter> parameters)
      : owner_(std::move(owner)), parameters_(std::move(parameters)) {}

  const std::string& owner() const { return owner_; }
  const std::vector<Parameter>& parameters() const { return parameters_; }

  /// The parameter called `name`, or nullptr.
  const Parameter* find(const std::string& name) const {
    for (const Parameter& p : parameters_)
      if (p.name == name) return &p;
    return nullptr;
  }
  /// The parameter called `name`; throws std::invalid_argument listing the valid names and ranges.
  const Parameter& at(const std::string& name) const {
    if (const Parameter* p = find(name)) return *p;
    throw std::invalid_argument(owner_ + ": unknown parameter \"" + name + "\"; valid: " + summary());
  }
  /// "name [range], ..." for error messages and --help texts.
  std::string summary() const {
    std::string s;
    for (const Parameter& p : parameters_)
      s += (s.empty() ? "" : ", ") + p.name + (p.range.empty() ? "" : " [" + p.range + "]");
    return s;
  }

  /// The value of `name` in `options` as text.
  std::string value(const Options& options, const std::string& name) const {
    return std::visit([&](const auto& field) { return detail::formatValue(field(const_cast<Options&>(options))); },
                      at(name).field);
  }

  /// Sets `name` from a typed value, after the range check (std::invalid_argument if outside).
  template <class T>
  void set(Options& options, const std::string& name, T value) const {
    const Parameter& p = at(name);
    std::visit(
        [&](const auto& field) {
          using Stored = std::remove_reference_t<decltype(field(options))>;
          if constexpr (std::is_same_v<Stored, std::string> || std::is_convertible_v<T, std::string>) {
            if constexpr (std::is_same_v<Stored, std::string> && std::is_convertible_v<T, std::string>) {
              const std::string v(value);
              checkWord(p, v);
              field(options) = v;
            } else {
              throw std::invalid_argument(owner_ + ": parameter " + name + " has another type");
            }
          } else if constexpr (std::is_same_v<Stored, bool>) {
            field(options) = static_cast<bool>(value);
          } else {
            check(p, static_cast<double>(value));
            field(options) = static_cast<Stored>(value);
          }
        },
        p.field);
    if (p.after_set) p.after_set(options);
  }
  /// Sets `name` from text ("1.5", "0", "true"); std::invalid_argument for malformed text or a
  /// value outside the range.
  void setFromString(Options& options, const std::string& name, const std::string& text) const {
    const Parameter& p = at(name);
    std::visit(
        [&](const auto& field) {
          std::remove_reference_t<decltype(field(options))> v{};
          if (!detail::parseValue(text, v))
            throw std::invalid_argument(owner_ + ": parameter " + name + ": cannot read \"" + text + "\"");
          set(options, name, v);
        },
        p.field);
  }

  /// Throws std::invalid_argument naming the first member of `options` outside its range.
  void validate(const Options& options) const {
    for (const Parameter& p : parameters_)
      std::visit(
          [&](const auto& field) {
            const auto v = field(const_cast<Options&>(options));
            using V = std::remove_const_t<decltype(v)>;
            if constexpr (std::is_same_v<V, std::string>)
              checkWord(p, v);
            else if constexpr (!std::is_same_v<V, bool>)
              check(p, static_cast<double>(v));
          },
          p.field);
  }

  /// The Markdown table of docs/planner.md: name, default (from `defaults`), range, meaning.
  std::string markdown(const Options& defaults) const {
    std::ostringstream os;
    os << "| name | default | range | meaning |\n|---|---|---|---|\n";
    for (const Parameter& p : parameters_)
      os << "| `" << p.name << "` | " << value(defaults, p.name) << " | "
         << (p.range.empty() ? "any" : "`" + p.range + "`") << " | " << p.doc << " |\n";
    return os.str();
  }

 private:
  void check(const Parameter& p, double v) const {
    double lo = 0.0, hi = 0.0;
    if (detail::rangeBounds(p.range, lo, hi) && !(v >= lo && v <= hi))
      throw std::invalid_argument(owner_ + ": " + p.name + " = " + detail::formatValue(v) + " is outside its range " +
                                  detail::formatValue(lo) + " to " + detail::formatValue(hi));
  }

  void checkWord(const Parameter& p, const std::string& v) const {
    if (!detail::inList(p.range, v))
      throw std::invalid_argument(owner_ + ": " + p.name + " = \"" + v + "\" is not one of " + p.range);
  }

  std::string owner_;
  std::vector<Parameter> parameters_;
};

}  // namespace ompl_kino_ro::planners
