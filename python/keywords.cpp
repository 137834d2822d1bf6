#include "keywords.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace py = pybind11;

namespace codrive::python {

namespace {

std::string optionName(std::string keyword) {
  std::replace(keyword.begin(), keyword.end(), '_', '-');
  return "--" + keyword;
}

std::string keywordName(const CLI::Option& option) {
  std::string name = option.get_name();
  name.erase(0, name.find_first_not_of('-'));
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

std::string text(const py::handle& value) {
  const py::module_ os = py::module_::import("os");
  if (py::hasattr(value, "__fspath__")) return os.attr("fspath")(value).cast<std::string>();
  return py::str(value).cast<std::string>();  // str() of a float is its shortest exact form
}

}  // namespace

void parseKeywords(CLI::App& app, const py::kwargs& kwargs, const std::string& function) {
  std::vector<std::string> args;  // the command line, in order
  for (const auto& [key, value] : kwargs) {
    const std::string keyword = key.cast<std::string>();
    const CLI::Option* option = app.get_option_no_throw(optionName(keyword));
    if (!option) throw py::type_error(function + "() got an unexpected keyword argument '" + keyword + "'");
    if (value.is_none()) continue;
    const std::string name = optionName(keyword);
    if (py::isinstance<py::bool_>(value)) {
      const bool on = value.cast<bool>();
      if (option->get_expected_max() == 0) {  // a flag
        if (on) args.push_back(name);
      } else {
        args.insert(args.end(), {name, on ? "on" : "off"});
      }
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      std::string list;
      for (const py::handle item : value) list += (list.empty() ? "" : ",") + text(item);
      args.insert(args.end(), {name, list});
    } else {
      args.insert(args.end(), {name, text(value)});
    }
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw InputError("", 0, function + "(): " + e.what());
  }
}

std::string keywordDoc(const std::string& summary, const CLI::App& app) {
  std::string doc = summary + "\n\nKeyword arguments (None: the default):\n";
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_name().rfind("--", 0) != 0) continue;  // the help flag, positionals
    doc += "  " + keywordName(*option);
    if (!option->get_default_str().empty()) doc += "=" + option->get_default_str();
    doc += ": " + option->get_description() + "\n";
  }
  return doc;
}

}  // namespace codrive::python
