#include "PrecisionDVRInstallation.h"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

// Relative paths of the layout, from the root CMakeLists.txt
// (Plugin/CMakeLists.txt passes them).
#ifndef PRECISIONDVR_PLUGIN_DESTINATION
#error "PRECISIONDVR_PLUGIN_DESTINATION must be defined (Plugin/CMakeLists.txt)"
#endif

namespace fs = std::filesystem;

namespace pdvr
{
namespace installation
{
Layout FromPlugin(const std::string& pluginFile)
{
  Layout layout;
  if (pluginFile.empty())
  {
    return layout;
  }
  std::error_code error;
  fs::path plugin = fs::weakly_canonical(fs::path(pluginFile), error);
  if (error)
  {
    plugin = fs::path(pluginFile).lexically_normal();
  }
  layout.Plugin = plugin.string();
  // The plugin's folder must end in the plugin destination, component by
  // component; the prefix is what comes before it.
  fs::path folder = plugin.parent_path();
  const fs::path destination = fs::path(PRECISIONDVR_PLUGIN_DESTINATION).lexically_normal();
  std::vector<fs::path> parts(destination.begin(), destination.end());
  for (auto part = parts.rbegin(); part != parts.rend(); ++part)
  {
    if (folder.filename() != *part)
    {
      return layout;
    }
    folder = folder.parent_path();
  }
  layout.Prefix = folder.string();
  layout.CommandLine = (folder / PRECISIONDVR_COMMAND_LINE).string();
  layout.PythonPackages = (folder / PRECISIONDVR_PYTHON_DESTINATION).string();
  layout.Data = (folder / PRECISIONDVR_DATA_DESTINATION).string();
  return layout;
}

std::string PluginFile()
{
  Dl_info info;
  if (dladdr(reinterpret_cast<const void*>(&PluginFile), &info) == 0 || !info.dli_fname)
  {
    return std::string();
  }
  return info.dli_fname;
}

const Layout& This()
{
  static const Layout layout = FromPlugin(PluginFile());
  return layout;
}
} // namespace installation
} // namespace pdvr

const char* PrecisionDVRInstallationPath(const char* part)
{
  if (!part)
  {
    return nullptr;
  }
  const pdvr::installation::Layout& layout = pdvr::installation::This();
  const struct
  {
    const char* name;
    const std::string* path;
  } parts[] = { { "prefix", &layout.Prefix }, { "plugin", &layout.Plugin },
    { "command-line", &layout.CommandLine }, { "python", &layout.PythonPackages }, { "data", &layout.Data } };
  for (const auto& p : parts)
  {
    if (std::strcmp(part, p.name) == 0)
    {
      return p.path->c_str();
    }
  }
  return nullptr;
}
