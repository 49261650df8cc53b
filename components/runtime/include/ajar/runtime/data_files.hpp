// Where ajar's shipped files are found: deployments, QoS profiles, robots, worlds and traces.
//
// An installed ajar keeps them under <prefix>/share/ajar/ in the layout of the source tree
// (share/ajar/deployments/sim.pbtxt, share/ajar/hw_emulators/worlds/default.pbtxt, ...), so the
// relative paths inside the files (a deployment's "../hw_emulators/worlds/...") hold in both.
// The prefix is found from the running binary (/proc/self/exe is <prefix>/bin/NAME), never from
// a path baked in at build time: a copied or relocated install works, and nothing points back
// into the source tree. No DDS; ajar_data_files has no dependencies.
#pragma once

#include <string>

namespace ajar::runtime {

/// `<prefix>/share/ajar` of the running binary when that folder exists, else "" (a binary run
/// from a build tree without one). `exe` replaces /proc/self/exe (tests).
std::string installed_data_dir(const std::string& exe = "");

/// `path` as given when it is absolute or exists relative to the working directory (a source
/// checkout, or a file of the user's); else the same relative path under installed_data_dir()
/// when that file exists there; else `path` unchanged, so the caller's error names what the user
/// asked for. `data_dir` replaces installed_data_dir() (tests).
std::string find_data_file(const std::string& path, const std::string& data_dir = "");

}  // namespace ajar::runtime
