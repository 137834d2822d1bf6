#pragma once
// Writes identified values into a vehicle file's text: the value after `key:` is replaced in
// place, the rest of the line (its comment) and every other line stay as they are. Keys are
// full paths of the top-level sections ("tyre.front.pacejka_b_1", "aero.drag_coeff_ns2pm2"),
// so the `sim:` section's own keys of the same name are never touched. Free of I/O.
#include <map>
#include <string>

namespace codrive::identify {

/// `text` with each path's value replaced and `header` on top as comment lines marked
/// "# identify: " (a previous such header at the top is dropped, so re-identifying a file does
/// not pile them up). Throws InputError(file, 0, ...) when a path is not a key of
/// model::vehicleParamsTable(), its value (as written) is outside the key's range, or the path is
/// not in the text: identify never writes a file the loader would refuse for its keys.
std::string patchVehicleYaml(const std::string& text, const std::map<std::string, double>& values,
                             const std::string& header, const std::string& file);

/// Shortest text that reads back as the same double to 6 significant digits.
std::string yamlNumber(double value);

}  // namespace codrive::identify
