#include "command.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#ifndef OKR_VERSION
#error "OKR_VERSION (the project version) must be defined by the build"
#endif

namespace ompl_kino_ro::cli {
namespace {

constexpr const char* kTool = "ompl_kino_ro";
constexpr std::size_t kHelpWidth = 100;       // columns of the --help text
constexpr std::size_t kMaxOptionColumn = 30;  // longer "--name VALUE" cells get their help on the next line

const Option kHelpOption{"help", "", "print this help and exit"};

/// Edit distance (insert, delete, substitute), for "did you mean" hints.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// The closest of `names` to `key` within two edits, else "" (for "did you mean" hints).
std::string closest(const std::string& key, const std::vector<std::string>& names) {
  constexpr std::size_t kMaxEdits = 2;
  std::string best;
  std::size_t best_distance = kMaxEdits + 1;
  for (const auto& n : names) {
    const std::size_t d = editDistance(key, n);
    if (d < best_distance) best_distance = d, best = n;
  }
  return best;
}

std::string optionHint(const std::string& key, const std::vector<std::string>& names) {
  const std::string c = closest(key, names);
  return c.empty() ? "" : "; did you mean --" + c + "?";
}

std::string optionCell(const Option& o) { return "--" + o.name + (o.value.empty() ? "" : " " + o.value); }

/// `text` word-wrapped to kHelpWidth, every line indented by `indent` columns except the first,
/// which starts at column `first_column`.
std::string wrap(const std::string& text, std::size_t indent, std::size_t first_column) {
  std::ostringstream out;
  std::istringstream words(text);
  std::string word;
  std::size_t column = first_column;
  bool line_empty = true;
  while (words >> word) {
    if (!line_empty && column + 1 + word.size() > kHelpWidth) {
      out << "\n" << std::string(indent, ' ');
      column = indent;
      line_empty = true;
    }
    if (!line_empty) out << ' ', ++column;
    out << word;
    column += word.size();
    line_empty = false;
  }
  return out.str();
}

const Command* findCommand(const std::string& name) {
  const auto it = registry().find(name);
  return it == registry().end() ? nullptr : &it->second;
}

bool isHelp(const std::string& a) { return a == "--help" || a == "-h"; }

}  // namespace

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

Args::Args(int argc, char** argv, const std::vector<Option>& options) {
  auto declared = [&](const std::string& key) -> const Option* {
    for (const auto& o : options)
      if (o.name == key) return &o;
    return nullptr;
  };
  std::vector<std::string> names;
  for (const auto& o : options) names.push_back(o.name);
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || a.size() <= 2) {
      positionals_.push_back(a);
      continue;
    }
    std::string key = a.substr(2);
    const auto eq = key.find('=');
    const bool inline_value = eq != std::string::npos;
    const std::string value = inline_value ? key.substr(eq + 1) : "";
    if (inline_value) key = key.substr(0, eq);
    const Option* o = declared(key);
    if (!o) {
      std::string valid;
      for (const auto& n : names) valid += (valid.empty() ? "--" : ", --") + n;
      throw UsageError("unknown option --" + key + optionHint(key, names) + " (valid: " + valid + ")");
    }
    if (o->value.empty()) {
      if (inline_value) throw UsageError("--" + key + " is a flag and takes no value (got '" + value + "')");
      values_[key].push_back("1");
    } else if (inline_value) {
      values_[key].push_back(value);
    } else {
      if (i + 1 >= argc) throw UsageError("--" + key + " needs a value (" + o->value + ")");
      values_[key].push_back(argv[++i]);
    }
  }
}

std::string Args::get(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second.back();
}

std::string Args::require(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw UsageError("missing --" + key);
  return it->second.back();
}

std::vector<std::string> Args::all(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::getDouble(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const std::string s = get(key, "");
  try {
    std::size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw UsageError("--" + key + " expects a finite number, got '" + s + "'");
  }
}

long Args::getInt(const std::string& key, long fallback) const {
  if (!has(key)) return fallback;
  const std::string s = get(key, "");
  try {
    std::size_t pos = 0;
    const long v = std::stol(s, &pos);
    if (pos != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw UsageError("--" + key + " expects an integer, got '" + s + "'");
  }
}

std::vector<double> Args::getTriple(const std::string& key) const {
  const std::string s = require(key);
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t pos = 0;
      const double v = std::stod(item, &pos);
      if (pos != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw UsageError("--" + key + " expects x,y,z with finite numbers, got '" + s + "'");
    }
  }
  if (out.size() != 3) throw UsageError("--" + key + " expects three numbers x,y,z, got '" + s + "'");
  return out;
}

std::string usage(const Command& c) {
  std::ostringstream out;
  std::istringstream forms(c.synopsis);
  std::string form;
  bool first = true;
  while (std::getline(forms, form)) {
    out << (first ? "usage: " : "       ") << kTool << " " << c.name << (form.empty() ? "" : " " + form) << "\n";
    first = false;
  }
  if (first) out << "usage: " << kTool << " " << c.name << "\n";
  out << "\n" << wrap(c.summary, 0, 0) << "\n\noptions:\n";
  std::vector<Option> all = c.options;
  all.push_back(kHelpOption);
  std::size_t column = 0;
  for (const auto& o : all) column = std::max(column, std::min(optionCell(o).size(), kMaxOptionColumn));
  const std::size_t help_column = 2 + column + 2;
  for (const auto& o : all) {
    const std::string cell = "  " + optionCell(o);
    out << cell;
    if (cell.size() + 2 > help_column)
      out << "\n" << std::string(help_column, ' ');
    else
      out << std::string(help_column - cell.size(), ' ');
    out << wrap(o.help, help_column, help_column) << "\n";
  }
  if (!c.details.empty()) out << "\n" << wrap(c.details, 0, 0) << "\n";
  return out.str();
}

std::string toolUsage() {
  std::ostringstream out;
  out << "usage: " << kTool << " <command> [options]\n"
      << "       " << kTool << " <command> --help   (the command's options)\n"
      << "       " << kTool << " --version\n\ncommands:\n";
  std::size_t column = 0;
  for (const auto& [name, c] : registry()) column = std::max(column, name.size());
  for (const auto& [name, c] : registry())
    out << "  " << name << std::string(column - name.size() + 2, ' ') << wrap(c.summary, column + 4, column + 4)
        << "\n";
  out << "\nSee docs/cli.md for every option and output format.\n";
  return out.str();
}

int dispatch(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << toolUsage();
    return 2;
  }
  const std::string first = argv[1];
  if (isHelp(first)) {
    std::cout << toolUsage();
    return 0;
  }
  if (first == "--version") {
    std::cout << kTool << " " << OKR_VERSION << "\n";
    return 0;
  }
  // `ompl_kino_ro help [COMMAND]`
  const bool help_command = first == "help";
  const std::string name = help_command && argc > 2 ? argv[2] : first;
  const Command* c = findCommand(name);
  if (help_command && argc == 2) {
    std::cout << toolUsage();
    return 0;
  }
  if (!c) {
    std::vector<std::string> names;
    for (const auto& [n, cmd] : registry()) names.push_back(n);
    std::string valid;
    for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
    const std::string near = closest(name, names);
    const std::string hint = near.empty() ? "" : "; did you mean " + near + "?";
    std::cerr << kTool << ": unknown command '" << name << "'" << hint << " (commands: " << valid << "; try --help)\n";
    return 2;
  }
  if (help_command || std::any_of(argv + 2, argv + argc, [](const char* a) { return isHelp(a); })) {
    std::cout << usage(*c);
    return 0;
  }
  try {
    const Args args(argc - 2, argv + 2, c->options);
    return c->run(args);
  } catch (const std::exception& e) {
    std::cerr << kTool << " " << name << ": " << e.what() << "\n";
    return 2;
  }
}

std::vector<std::pair<std::string, std::string>> assignmentsArg(const Args& a, const std::string& key) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!a.has(key)) return out;
  std::stringstream ss(a.get(key, ""));
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--" + key + " expects name=value[,name=value...], got '" + item + "'");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  if (out.empty()) throw UsageError("--" + key + " is empty");
  return out;
}

}  // namespace ompl_kino_ro::cli
