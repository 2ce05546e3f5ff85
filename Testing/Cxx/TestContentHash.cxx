// The render cache's keys hash the voxels with SHA-256 (a collision would
// serve another volume's image): the standard's test vectors (FIPS 180-4
// examples, also in RFC 6234), the framing of fields, and copies.
#include "ContentHash.h"
#include "RenderCache.h"
#include "TestHarness.h"

#include <string>
#include <vector>

int main()
{
  PDVR_CHECK(pdvr::Sha256Hex("", 0) == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  PDVR_CHECK(pdvr::Sha256Hex("abc", 3) == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const std::string two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  PDVR_CHECK(pdvr::Sha256Hex(two.data(), two.size()) ==
    "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  const std::string million(1000000, 'a');
  PDVR_CHECK(pdvr::Sha256Hex(million.data(), million.size()) ==
    "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");

  // One field: the SHA-256 of its 8-byte little-endian length and its bytes.
  pdvr::ContentHash h;
  h.Add(std::string("abc"));
  const unsigned char framed[] = { 3, 0, 0, 0, 0, 0, 0, 0, 'a', 'b', 'c' };
  PDVR_CHECK(h.Hex() == pdvr::Sha256Hex(framed, sizeof framed));
  PDVR_CHECK(h.Hex().size() == 64);

  // Field boundaries count; Hex() does not end the hash; copies go on alone.
  pdvr::ContentHash a, b;
  a.Add(std::string("ab"));
  a.Add(std::string("c"));
  b.Add(std::string("a"));
  b.Add(std::string("bc"));
  PDVR_CHECK(a.Hex() != b.Hex());
  pdvr::ContentHash c = a;
  PDVR_CHECK(c.Hex() == a.Hex());
  c.Add(1.0);
  PDVR_CHECK(c.Hex() != a.Hex());
  const std::string before = a.Hex();
  PDVR_CHECK(a.Hex() == before);
  b = a;
  PDVR_CHECK(b.Hex() == before);

  // One differing voxel anywhere in a 1 MiB volume changes the hash.
  std::vector<double> voxels(1 << 17, 0.25);
  pdvr::ContentHash v0;
  v0.Add(voxels.data(), voxels.size() * sizeof(double));
  voxels[voxels.size() / 2] = 0.25000000000000006;
  pdvr::ContentHash v1;
  v1.Add(voxels.data(), voxels.size() * sizeof(double));
  PDVR_CHECK(v0.Hex() != v1.Hex());

  // Cache entries are named by the SHA-256 of their key text.
  pdvr::RenderCache cache;
  PDVR_CHECK(cache.Open("/tmp/pdvr-test-content-hash").empty());
  pdvr::ContentHash k;
  k.Add(std::string("some key"));
  PDVR_CHECK(cache.PathOf("some key") == "/tmp/pdvr-test-content-hash/" + k.Hex() + ".pdvrimg");
  return PDVR_TEST_RESULT();
}
