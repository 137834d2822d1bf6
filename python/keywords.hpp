#pragma once
// Keyword arguments as a command's options: each becomes --name value (underscores as dashes)
// and is parsed by the option definitions the command line registers, so names, defaults,
// ranges and choices are the command's own.
#include <CLI/CLI.hpp>
#include <pybind11/pybind11.h>

#include <string>

namespace codrive::python {

/// Parses the keyword arguments into the options `app` was registered with. A value of None is
/// the option's default; True/False is a flag given or not, or "on"/"off" for an on|off option; a
/// list is a comma list (e.g. study's stack); a path-like object (a Track among them) its path.
/// An unknown name -> TypeError; a value the option refuses -> codrive.InputError.
void parseKeywords(CLI::App& app, const pybind11::kwargs& kwargs, const std::string& function);

/// A docstring: the summary, then each option of `app` as its keyword argument, with its default
/// and what it is (the command line's help text).
std::string keywordDoc(const std::string& summary, const CLI::App& app);

}  // namespace codrive::python

namespace codrive::python {

/// A command's options from its track (None: the command's default) and keyword arguments:
/// add(app, options) is the command's registration (e.g. app::addSimulateOptions).
template <class Options, class Add>
Options parseOptions(Add add, const pybind11::object& track, pybind11::kwargs kwargs, const std::string& function) {
  if (!track.is_none()) kwargs["track"] = track;
  Options options;
  CLI::App app;
  app.set_help_flag();
  add(&app, options);
  parseKeywords(app, kwargs, function);
  return options;
}

/// keywordDoc of the options add registers.
template <class Options, class Add>
std::string optionsDoc(Add add, const std::string& summary) {
  Options options;
  CLI::App app;
  app.set_help_flag();
  add(&app, options);
  return keywordDoc(summary, app);
}

}  // namespace codrive::python
