#include "persistence/store_keys.hpp"

#include <gtest/gtest.h>

namespace cog::persistence {
namespace {

TEST(StoreKeys, IdHexIsFixedWidthAndSortsNumerically) {
  EXPECT_EQ(id_hex(0), "0000000000000000");
  EXPECT_EQ(id_hex(255), "00000000000000ff");
  EXPECT_EQ(id_hex(0x123456789abcdef0ull), "123456789abcdef0");
  EXPECT_LT(id_hex(9), id_hex(10));
  EXPECT_LT(id_hex(255), id_hex(256));
  EXPECT_EQ(parse_id_hex("00000000000000ff"), 255u);
  EXPECT_FALSE(parse_id_hex("00000000000000FF"));  // upper case is not written
  EXPECT_FALSE(parse_id_hex("ff"));
  EXPECT_FALSE(parse_id_hex("000000000000000g"));
}

TEST(StoreKeys, KeysFollowTheDocumentedSchema) {
  EXPECT_EQ(keys::index(3), "i/0000000000000003");
  EXPECT_EQ(keys::age(3), "c/0000000000000003/a");
  EXPECT_EQ(keys::module(3, "arm/left"), "c/0000000000000003/m/arm/left");
  EXPECT_EQ(keys::model(3, "mover"), "c/0000000000000003/r/mover");
  EXPECT_EQ(keys::seal(3), "c/0000000000000003/s");
  // Within a checkpoint the age comes first and the seal last, in byte order.
  EXPECT_LT(keys::age(3), keys::module(3, ""));
  EXPECT_LT(keys::module(3, "\xff"), keys::model(3, ""));
  EXPECT_LT(keys::model(3, "\xff\xff"), keys::seal(3));
  EXPECT_LT(keys::seal(3), keys::age(4));
}

TEST(StoreKeys, ParseDataRoundTripsAndRejectsMalformed) {
  auto m = keys::parse_data(keys::module(7, "a/b"));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->id, 7u);
  EXPECT_EQ(m->kind, 'm');
  EXPECT_EQ(m->name, "a/b");
  auto s = keys::parse_data(keys::seal(9));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, 's');
  EXPECT_FALSE(keys::parse_data("c/0000000000000003/x"));
  EXPECT_FALSE(keys::parse_data("c/0000000000000003/s/extra"));
  EXPECT_FALSE(keys::parse_data("c/0000000000000003/m/"));  // empty name
  EXPECT_FALSE(keys::parse_data("c/000000000000003/a"));
  EXPECT_FALSE(keys::parse_data("x/0000000000000003/a"));
  EXPECT_EQ(keys::parse_index("i/0000000000000010"), 16u);
  EXPECT_FALSE(keys::parse_index("i/10"));
}

TEST(StoreKeys, U64AndMarkerAndSealRoundTrip) {
  EXPECT_EQ(encode_u64(0x0102030405060708ull), std::string("\x01\x02\x03\x04\x05\x06\x07\x08", 8));
  EXPECT_EQ(decode_u64(encode_u64(42)), 42u);
  EXPECT_FALSE(decode_u64("1234567"));
  EXPECT_EQ(marker_value(1), "cog-checkpoints v1");
  EXPECT_EQ(parse_marker("cog-checkpoints v12"), 12u);
  EXPECT_FALSE(parse_marker("cog-checkpoints v"));
  EXPECT_FALSE(parse_marker("cog-checkpoints v1x"));
  EXPECT_FALSE(parse_marker("something else"));
  Seal seal{0xdeadbeefcafef00dull, 10000, 3};
  std::string enc = encode_seal(seal);
  EXPECT_EQ(enc.size(), 20u);
  auto back = decode_seal(enc);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->checksum, seal.checksum);
  EXPECT_EQ(back->module_count, 10000u);
  EXPECT_EQ(back->model_count, 3u);
  EXPECT_FALSE(decode_seal(enc.substr(1)));
  enc[0] = 'X';
  EXPECT_FALSE(decode_seal(enc));
}

TEST(StoreKeys, HasherIsFnvOfLengthFramedEntries) {
  // Hand-computed: FNV-1a 64 over 8-byte big-endian lengths and the bytes.
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto feed = [&](const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 0x100000001b3ull;
    }
  };
  feed(encode_u64(1));
  feed("k");
  feed(encode_u64(2));
  feed("vv");
  EntryHasher e;
  e.add("k", "vv");
  EXPECT_EQ(e.value(), h);
  // Shifting a boundary between key and value changes the checksum.
  EntryHasher a, b;
  a.add("ab", "c");
  b.add("a", "bc");
  EXPECT_NE(a.value(), b.value());
  // So does the order of entries.
  EntryHasher x, y;
  x.add("1", "a");
  x.add("2", "b");
  y.add("2", "b");
  y.add("1", "a");
  EXPECT_NE(x.value(), y.value());
}

TEST(StoreKeys, PrintableKeyEscapesAndTruncates) {
  EXPECT_EQ(printable_key(std::string("a\x01z", 3)), "a\\x01z");
  EXPECT_EQ(printable_key(std::string(100, 'q')), std::string(60, 'q') + "...");
}

}  // namespace
}  // namespace cog::persistence
