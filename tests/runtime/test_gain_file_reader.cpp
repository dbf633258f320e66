// The runtime's gain-file building blocks, independent of the exporter: SHA-256 against the
// FIPS 180-4 / sha256sum vectors, the strict JSON reader, and the canonical serialisation.
#include <gtest/gtest.h>

#include <string>

#include "runtime/json.hpp"
#include "runtime/sha256.hpp"

namespace {

using tras::runtime::sha256_hex;
namespace json = tras::runtime::json;

TEST(Sha256, MatchesReferenceVectors) {
  // Vectors from FIPS 180-4 examples, cross-checked with coreutils sha256sum.
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Padding edge cases: 55 bytes (one block) and 64 bytes (a second padding block).
  EXPECT_EQ(sha256_hex(std::string(55, 'x')),
            "d5e285683cd4efc02d021a5c62014694958901005d6f71e89e0989fac77e4072");
  EXPECT_EQ(sha256_hex(std::string(64, 'x')),
            "7ce100971f64e7001e8fe5a51973ecdfe1ced42befe7ee8d5fd6219506b5393c");
}

TEST(StrictJson, AcceptsValidDocumentAndRoundTripsDoubles) {
  const auto r =
      json::parse(R"( {"a": [1, -2.5e-3, 0.1, 1e300], "b": {"c": "x\ty\u00e9"}, "d": null} )");
  ASSERT_TRUE(r.ok) << r.error;
  const json::Value* a = r.value.find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->array.size(), 4u);
  EXPECT_EQ(a->array[1].number, -2.5e-3);
  EXPECT_EQ(a->array[2].number, 0.1);
  EXPECT_EQ(r.value.find("b")->find("c")->string, "x\ty\xc3\xa9");
  // Shortest round-trip numbers: formatting then parsing gives the same bits.
  for (double v : {0.1, 1.0 / 3.0, -1234.5678e-200, 5e-324, 1.7976931348623157e308}) {
    const auto p = json::parse(json::formatNumber(v));
    ASSERT_TRUE(p.ok);
    EXPECT_EQ(p.value.number, v) << json::formatNumber(v);
  }
}

TEST(StrictJson, RefusesMalformedInputWithLine) {
  const char* bad[] = {
      "{\"a\": 1,}",           // trailing comma
      "{\"a\": 01}",           // leading zero
      "{\"a\": NaN}",          // not JSON
      "{\"a\": 1e999}",        // overflows a double
      "{\"a\": 1, \"a\": 2}",  // duplicate key
      "{\"a\": 1} x",          // trailing text
      "[1, 2",                 // unterminated
      "{\"a\": \"\x01\"}",     // raw control character
      "// c\n{}",              // comments
  };
  for (const char* t : bad) {
    const auto r = json::parse(t);
    EXPECT_FALSE(r.ok) << t;
    EXPECT_FALSE(r.error.empty()) << t;
  }
  const auto r = json::parse("{\n\"a\":\n tru}");
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.line, 3);
  std::string deep(100, '[');
  EXPECT_FALSE(json::parse(deep + std::string(100, ']')).ok);
}

// 100 000 distinct keys are read, and the same with the last key repeated is refused at that key
// (the duplicate check was quadratic: 72 s to refuse; a set makes it linear).
TEST(StrictJson, ManyKeysAcceptedAndLateDuplicateRefused) {
  constexpr int kKeys = 100000;
  std::string t = "{";
  for (int i = 0; i < kKeys; ++i)
    t += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ",\n";
  const std::string dup = t + "\"k99999\": 0}";
  t += "\"last\": -1}";
  const auto ok = json::parse(t);
  ASSERT_TRUE(ok.ok) << ok.error;
  ASSERT_EQ(ok.value.object.size(), static_cast<size_t>(kKeys + 1));
  EXPECT_EQ(ok.value.find("k54321")->number, 54321.0);
  EXPECT_EQ(ok.value.find("last")->number, -1.0);
  const auto r = json::parse(dup);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.error, "duplicate object key");
  EXPECT_EQ(r.line, kKeys + 1);
  // Keys equal after unescaping are duplicates too.
  const auto esc = json::parse(R"({"ab": 1, "a\u0062": 2})");
  ASSERT_FALSE(esc.ok);
  EXPECT_EQ(esc.error, "duplicate object key");
}

TEST(StrictJson, CanonicalFormIgnoresLayoutAndKeyOrder) {
  const auto a = json::parse("{\"b\": [1.0, 2e0], \"a\": {\"y\": true, \"x\": \"q\\\"\"}}");
  const auto b = json::parse("{ \"a\" : { \"x\":\"q\\\"\", \"y\":true }, \"b\":[1,2] }");
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(json::canonical(a.value), R"({"a":{"x":"q\"","y":true},"b":[1,2]})");
  EXPECT_EQ(json::canonical(a.value), json::canonical(b.value));
  EXPECT_EQ(json::canonical(a.value, "b"), R"({"a":{"x":"q\"","y":true}})");
}

}  // namespace
