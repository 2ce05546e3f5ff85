// Where the parts of this PrecisionDVR are, found from the plugin's own
// shared library: the plugin, the command line (the launcher
// precision-dvr), the Python packages and the real volumes' default folder.
// The build tree and an install (`cmake --install build --prefix PREFIX`)
// share one layout, so only paths relative to the prefix are compiled in
// (the root CMakeLists.txt lists them); a prefix moved elsewhere, or a
// plugin loaded through a link, is found where it is:
//
//   PREFIX/lib/PrecisionDVR/PrecisionDVR/PrecisionDVR.so  the plugin
//   PREFIX/bin/precision-dvr                     the command line
//   PREFIX/lib/python3.X/site-packages           precisiondvr, precisiondvr_vtk
//   PREFIX/share/PrecisionDVR/data               the real volumes' default
//                                                (PRECISIONDVR_DATA wins)
//
// For the GUI: pdvr::installation::This().CommandLine is what to start for
// `precision-dvr audit`; PythonPackages is the one PYTHONPATH entry that a
// pvpython or in-process Python run needs. PrecisionDVRInstallationPath()
// gives the same from C (ctypes in the install test).
#pragma once

#include <string>

namespace pdvr
{
namespace installation
{
struct Layout
{
  std::string Prefix;         // "" when the plugin is not where the layout puts it
  std::string Plugin;         // the plugin's shared library, links resolved
  std::string CommandLine;    // PREFIX/bin/precision-dvr
  std::string PythonPackages; // PREFIX/lib/python3.X/site-packages
  std::string Data;           // PREFIX/share/PrecisionDVR/data
};

// The layout of the installation whose plugin file is `pluginFile`; every
// field but Plugin is empty when that file does not lie in
// PREFIX/<plugin destination>/ (a plugin copied somewhere else).
Layout FromPlugin(const std::string& pluginFile);

// The file this code was loaded from (dladdr): the plugin's shared library;
// "" where the platform cannot tell.
std::string PluginFile();

// FromPlugin(PluginFile()), computed once.
const Layout& This();
} // namespace installation
} // namespace pdvr

// part: "prefix", "plugin", "command-line", "python" or "data"; the path of
// This() (empty when unknown), or null for any other part.
extern "C" __attribute__((visibility("default"))) const char* PrecisionDVRInstallationPath(const char* part);
