// An on-disk cache of rendered images, so a re-run or an extended landscape
// renders only new points. An entry is keyed by a text naming everything that
// affects the image's bits; its file name is a hash of that text and the file
// holds the text itself, so a lookup never returns another key's image.
//
// Entries are written to a temporary file and renamed into place: an aborted
// or failed write (a full disk) leaves no half-written entry, and concurrent
// writers of the same key (MPI ranks) are harmless.
#pragma once

#include <string>
#include <vector>

namespace pdvr
{

class RenderCache
{
public:
  // An empty directory disables the cache. Open creates the directory.
  // Returns an empty string, or why the directory cannot be used.
  std::string Open(const std::string& directory);
  bool Enabled() const { return !this->Directory.empty(); }
  const std::string& GetDirectory() const { return this->Directory; }

  // True and fills values (exactly count doubles) on a hit. A missing,
  // truncated or foreign file is a miss.
  bool Load(const std::string& key, size_t count, std::vector<double>& values) const;

  // Returns an empty string, or a warning naming why the entry was not
  // written (the caller keeps its image; caching is best effort).
  std::string Store(const std::string& key, const std::vector<double>& values) const;

  // The file an entry for key lives in.
  std::string PathOf(const std::string& key) const;

private:
  std::string Directory;
};

} // namespace pdvr
