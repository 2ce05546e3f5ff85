#include "RenderCache.h"

#include "ContentHash.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

namespace pdvr
{

namespace
{
const char Magic[8] = { 'P', 'D', 'V', 'R', 'I', 'M', 'G', '1' };

// Byte planes: byte 0 of every double, then byte 1, ... Images rounded to
// p < 53 bits have zero low bytes, which deflate then compresses well.
std::vector<unsigned char> Shuffle(const std::vector<double>& v)
{
  const size_t n = v.size();
  std::vector<unsigned char> out(n * 8);
  const unsigned char* in = reinterpret_cast<const unsigned char*>(v.data());
  for (size_t i = 0; i < n; ++i)
  {
    for (int b = 0; b < 8; ++b)
    {
      out[b * n + i] = in[i * 8 + b];
    }
  }
  return out;
}

void Unshuffle(const std::vector<unsigned char>& planes, std::vector<double>& v)
{
  const size_t n = v.size();
  unsigned char* out = reinterpret_cast<unsigned char*>(v.data());
  for (size_t i = 0; i < n; ++i)
  {
    for (int b = 0; b < 8; ++b)
    {
      out[i * 8 + b] = planes[b * n + i];
    }
  }
}

bool MakeDirectories(const std::string& path, std::string& err)
{
  std::string partial;
  size_t pos = 0;
  while (pos != std::string::npos)
  {
    pos = path.find('/', pos + 1);
    partial = path.substr(0, pos);
    if (partial.empty())
    {
      continue;
    }
    if (::mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST)
    {
      err = "cannot create cache directory " + partial + ": " + std::strerror(errno);
      return false;
    }
  }
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    err = "cache path " + path + " is not a directory";
    return false;
  }
  return true;
}

bool WriteAll(int fd, const void* data, size_t bytes)
{
  const char* p = static_cast<const char*>(data);
  while (bytes > 0)
  {
    const ssize_t w = ::write(fd, p, bytes);
    if (w < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      return false;
    }
    p += w;
    bytes -= static_cast<size_t>(w);
  }
  return true;
}
}

std::string RenderCache::Open(const std::string& directory)
{
  this->Directory.clear();
  if (directory.empty())
  {
    return std::string();
  }
  std::string err;
  if (!MakeDirectories(directory, err))
  {
    return err;
  }
  if (::access(directory.c_str(), W_OK | X_OK) != 0)
  {
    return "cache directory " + directory + " is not writable";
  }
  this->Directory = directory;
  return std::string();
}

std::string RenderCache::PathOf(const std::string& key) const
{
  ContentHash h;
  h.Add(key);
  return this->Directory + "/" + h.Hex() + ".pdvrimg";
}

bool RenderCache::Load(const std::string& key, size_t count, std::vector<double>& values) const
{
  if (!this->Enabled())
  {
    return false;
  }
  FILE* f = std::fopen(this->PathOf(key).c_str(), "rb");
  if (!f)
  {
    return false;
  }
  bool ok = false;
  char magic[8];
  uint64_t keyLength = 0, n = 0, packed = 0;
  if (std::fread(magic, 1, 8, f) == 8 && std::memcmp(magic, Magic, 8) == 0 &&
    std::fread(&keyLength, 8, 1, f) == 1 && keyLength == key.size())
  {
    std::string stored(keyLength, '\0');
    if (std::fread(&stored[0], 1, keyLength, f) == keyLength && stored == key &&
      std::fread(&n, 8, 1, f) == 1 && n == count && std::fread(&packed, 8, 1, f) == 1 &&
      packed <= compressBound(static_cast<uLong>(count * 8)))
    {
      std::vector<unsigned char> z(packed);
      std::vector<unsigned char> planes(count * 8);
      uLongf size = static_cast<uLongf>(planes.size());
      if (std::fread(z.data(), 1, packed, f) == packed && std::fgetc(f) == EOF &&
        uncompress(planes.data(), &size, z.data(), static_cast<uLong>(packed)) == Z_OK &&
        size == planes.size())
      {
        values.resize(count);
        Unshuffle(planes, values);
        ok = true;
      }
    }
  }
  std::fclose(f);
  return ok;
}

std::string RenderCache::Store(const std::string& key, const std::vector<double>& values) const
{
  if (!this->Enabled())
  {
    return std::string();
  }
  const std::vector<unsigned char> planes = Shuffle(values);
  uLongf packed = compressBound(static_cast<uLong>(planes.size()));
  std::vector<unsigned char> z(packed);
  if (compress2(z.data(), &packed, planes.data(), static_cast<uLong>(planes.size()), 1) != Z_OK)
  {
    return "could not compress a cache entry";
  }
  const std::string path = this->PathOf(key);
  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(&tmp[0]);
  if (fd < 0)
  {
    return "cannot write to cache directory " + this->Directory + " (" + std::strerror(errno) +
      "); the image is kept, only not cached";
  }
  const uint64_t keyLength = key.size(), n = values.size(), size = packed;
  bool ok = WriteAll(fd, Magic, 8) && WriteAll(fd, &keyLength, 8) &&
    WriteAll(fd, key.data(), key.size()) && WriteAll(fd, &n, 8) && WriteAll(fd, &size, 8) &&
    WriteAll(fd, z.data(), packed);
  const int writeErrno = errno;
  ok = (::close(fd) == 0) && ok;
  if (ok)
  {
    ::chmod(tmp.c_str(), 0644);
    ok = std::rename(tmp.c_str(), path.c_str()) == 0;
  }
  if (!ok)
  {
    const int e = writeErrno ? writeErrno : errno;
    ::unlink(tmp.c_str());
    return "could not write cache entry in " + this->Directory + " (" + std::strerror(e) +
      "); the image is kept, only not cached";
  }
  return std::string();
}

} // namespace pdvr
