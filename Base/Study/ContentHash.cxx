#include "ContentHash.h"

#include <openssl/evp.h>

#include <stdexcept>

namespace pdvr
{

struct ContentHash::Context
{
  EVP_MD_CTX* Md = nullptr;
  Context() : Md(EVP_MD_CTX_new())
  {
    if (!this->Md || EVP_DigestInit_ex(this->Md, EVP_sha256(), nullptr) != 1)
    {
      EVP_MD_CTX_free(this->Md);
      throw std::runtime_error("OpenSSL could not start a SHA-256 digest");
    }
  }
  ~Context() { EVP_MD_CTX_free(this->Md); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
};

namespace
{
void Update(EVP_MD_CTX* md, const void* data, size_t bytes)
{
  if (bytes && EVP_DigestUpdate(md, data, bytes) != 1)
  {
    throw std::runtime_error("OpenSSL SHA-256 update failed");
  }
}

std::string HexOf(const unsigned char* digest, unsigned int n)
{
  static const char hex[] = "0123456789abcdef";
  std::string out(2 * n, '0');
  for (unsigned int i = 0; i < n; ++i)
  {
    out[2 * i] = hex[digest[i] >> 4];
    out[2 * i + 1] = hex[digest[i] & 0xf];
  }
  return out;
}

std::string Finish(EVP_MD_CTX* md)
{
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  if (EVP_DigestFinal_ex(md, digest, &n) != 1)
  {
    throw std::runtime_error("OpenSSL SHA-256 final failed");
  }
  return HexOf(digest, n);
}
}

ContentHash::ContentHash() : State(new Context) {}

ContentHash::~ContentHash() = default;

ContentHash::ContentHash(const ContentHash& other) : State(new Context)
{
  if (EVP_MD_CTX_copy_ex(this->State->Md, other.State->Md) != 1)
  {
    throw std::runtime_error("OpenSSL could not copy a SHA-256 digest");
  }
}

ContentHash& ContentHash::operator=(const ContentHash& other)
{
  if (this != &other && EVP_MD_CTX_copy_ex(this->State->Md, other.State->Md) != 1)
  {
    throw std::runtime_error("OpenSSL could not copy a SHA-256 digest");
  }
  return *this;
}

void ContentHash::Add(const void* data, size_t bytes)
{
  // The field's length first (8 bytes, little-endian), then its bytes.
  unsigned char length[8];
  for (int i = 0; i < 8; ++i)
  {
    length[i] = static_cast<unsigned char>(static_cast<std::uint64_t>(bytes) >> (8 * i));
  }
  Update(this->State->Md, length, sizeof length);
  Update(this->State->Md, data, bytes);
}

void ContentHash::Add(const std::string& text)
{
  this->Add(text.data(), text.size());
}

std::string ContentHash::Hex() const
{
  Context copy;
  if (EVP_MD_CTX_copy_ex(copy.Md, this->State->Md) != 1)
  {
    throw std::runtime_error("OpenSSL could not copy a SHA-256 digest");
  }
  return Finish(copy.Md);
}

std::string Sha256Hex(const void* data, size_t bytes)
{
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  if (EVP_Digest(data, bytes, digest, &n, EVP_sha256(), nullptr) != 1)
  {
    throw std::runtime_error("OpenSSL SHA-256 failed");
  }
  return HexOf(digest, n);
}

} // namespace pdvr
