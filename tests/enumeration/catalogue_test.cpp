#include "enumeration/catalogue.h"

#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <map>
#include <set>

#include "enumeration/canonical.h"
#include "tests/enumeration/print_networks.h"

namespace hisnet {
namespace {

EnumerationOptions exact_mode(bool labelled = false) {
  EnumerationOptions o;
  o.mode = EnumerationMode::Exact;
  o.labelled = labelled;
  o.limit = 0;
  return o;
}

std::vector<std::string> texts(const std::vector<EnumeratedNetwork>& list) {
  std::vector<std::string> out;
  for (const auto& e : list) out.push_back(e.network.to_string());
  return out;
}

// Independent reference: every network of content m is a series or parallel join of two
// smaller networks; generate all joins and deduplicate by catalogue form.
std::set<std::string> reference_set(const Complexity& m,
                                    std::map<std::string, std::set<std::string>>& memo) {
  const std::string key = m.to_string();
  if (auto it = memo.find(key); it != memo.end()) return it->second;
  std::set<std::string> out;
  if (m.total() == 1) {
    out.insert(m.R ? "R" : m.I ? "I" : "C");
  } else {
    for (int r = 0; r <= m.R; ++r) {
      for (int i = 0; i <= m.I; ++i) {
        for (int c = 0; c <= m.C; ++c) {
          const Complexity a{r, i, c}, b{m.R - r, m.I - i, m.C - c};
          if (a.total() == 0 || b.total() == 0) continue;
          for (const auto& x : reference_set(a, memo)) {
            for (const auto& y : reference_set(b, memo)) {
              // Rename apart so that the join has distinct element names.
              const SpNetwork nx =
                  parse_sp_network(x).renamed([](const std::string& s) { return s + "a"; });
              const SpNetwork ny =
                  parse_sp_network(y).renamed([](const std::string& s) { return s + "b"; });
              out.insert(canonical_network(SpNetwork::series({nx, ny})).to_string());
              out.insert(canonical_network(SpNetwork::parallel({nx, ny})).to_string());
            }
          }
        }
      }
    }
  }
  memo[key] = out;
  return out;
}

TEST(Enumeration, InterchangeableElementsOfOneKindFollowOeisA000084) {
  const std::uint64_t a000084[] = {1, 2, 4, 10, 24, 66, 180, 522, 1532, 4624, 14136};
  for (int n = 1; n <= 11; ++n) {
    EXPECT_EQ(count_networks({n, 0, 0}, EnumerationMode::Exact), a000084[n - 1]) << n;
    EXPECT_EQ(count_networks({0, 0, n}, EnumerationMode::Exact), a000084[n - 1]) << n;
  }
  for (int n = 1; n <= 8; ++n) {
    EXPECT_EQ(list_networks({0, n, 0}, exact_mode()).size(), a000084[n - 1]) << n;
  }
}

TEST(Enumeration, LabelledElementsFollowOeisA006351) {
  const std::uint64_t a006351[] = {1,     2,       8,        52,        472,         5504,
                                   78416, 1320064, 25637824, 564275648, 13879795712, 377332365568};
  for (int n = 1; n <= 12; ++n) {
    EXPECT_EQ(count_networks({n, 0, 0}, EnumerationMode::Exact, true), a006351[n - 1]) << n;
  }
  for (int n = 1; n <= 6; ++n) {
    EXPECT_EQ(list_networks({n, 0, 0}, exact_mode(true)).size(), a006351[n - 1]) << n;
  }
  // Mixed kinds labelled are the same as one kind labelled.
  EXPECT_EQ(count_networks({2, 2, 1}, EnumerationMode::Exact, true), 472u);
}

TEST(Enumeration, OneEachOfRICGivesEightExact) {
  EXPECT_EQ(count_networks({1, 1, 1}, EnumerationMode::Exact), 8u);
  EXPECT_EQ(list_networks({1, 1, 1}, exact_mode()).size(), 8u);
}

// docs/MODEL.md §7, the full candidate set, in table order.
const std::vector<std::string> kModelTable = {
    "R",           "I",           "C",           "R + I",       "R | I",      "R + C",
    "R | C",       "I + C",       "I | C",       "R + I + C",   "R | I | C",  "R + (I | C)",
    "I + (R | C)", "C + (R | I)", "R | (I + C)", "I | (R + C)", "C | (R + I)"};

TEST(Enumeration, OneEachOfRICGivesSeventeenUpTo) {
  const auto list = list_networks({1, 1, 1});
  ASSERT_EQ(list.size(), 17u);
  std::set<SpNetwork> got, want;
  for (const auto& e : list) got.insert(e.network);
  for (const auto& t : kModelTable) want.insert(parse_sp_network(t));
  EXPECT_EQ(got, want);
}

TEST(Enumeration, IdsOfOneEachOfRICMatchTheModelTable) {
  const auto list = list_networks({1, 1, 1});
  ASSERT_EQ(list.size(), kModelTable.size());
  for (size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(list[i].id, "N" + std::to_string(i + 1));
    EXPECT_EQ(list[i].network, parse_sp_network(kModelTable[i])) << list[i].id;
  }
}

TEST(Enumeration, ExactModeKeepsTheUpToIds) {
  const auto exact = list_networks({1, 1, 1}, exact_mode());
  ASSERT_EQ(exact.size(), 8u);
  EXPECT_EQ(exact.front().id, "N10");
  EXPECT_EQ(exact.back().id, "N17");
  const auto upto = list_networks({2, 1, 1});
  const auto exact2 = list_networks({2, 1, 1}, exact_mode());
  for (const auto& e : exact2) {
    EXPECT_EQ(upto[e.index - 1].network, e.network) << e.id;
  }
}

TEST(Enumeration, MatchesJoinAndDeduplicateReference) {
  for (const Complexity m : {Complexity{1, 1, 1}, Complexity{2, 1, 1}, Complexity{2, 2, 1},
                             Complexity{1, 0, 3}, Complexity{3, 1, 0}, Complexity{2, 2, 2}}) {
    std::map<std::string, std::set<std::string>> memo;
    const auto want = reference_set(m, memo);
    const auto list = list_networks(m, exact_mode());
    const auto got_list = texts(list);
    const std::set<std::string> got(got_list.begin(), got_list.end());
    EXPECT_EQ(got.size(), got_list.size()) << m.to_string() << ": duplicates";
    EXPECT_EQ(got, want) << m.to_string();
  }
}

TEST(Enumeration, EveryNetworkIsInCatalogueNamingWithNumbersInPrintOrder) {
  for (const auto& e : list_networks({2, 2, 2}, exact_mode())) {
    EXPECT_EQ(canonical_network(e.network), e.network) << e.network.to_string();
    // Numbers of one kind increase from left to right in the printed text.
    std::map<char, int> last;
    const std::string t = e.network.to_string();
    for (size_t i = 0; i < t.size(); ++i) {
      if ((t[i] == 'R' || t[i] == 'I' || t[i] == 'C') && i + 1 < t.size() &&
          std::isdigit(static_cast<unsigned char>(t[i + 1]))) {
        const int number = t[i + 1] - '0';
        EXPECT_GT(number, last[t[i]]) << t;
        last[t[i]] = number;
      }
    }
  }
}

TEST(Enumeration, ReversedSameKindNamesAreOneNetwork) {
  const auto list = list_networks({2, 0, 0}, exact_mode());
  ASSERT_EQ(texts(list), (std::vector<std::string>{"R1 + R2", "R1 | R2"}));
  EXPECT_EQ(parse_sp_network("R2 + R1"), list[0].network);
}

TEST(Enumeration, ASingleElementOfAKindUsesTheBareLetter) {
  const auto list = list_networks({2, 0, 1});
  EXPECT_EQ(list[0].network.to_string(), "R");
  EXPECT_EQ(list[1].network.to_string(), "C");
  std::set<std::string> all;
  for (const auto& t : texts(list)) all.insert(t);
  EXPECT_TRUE(all.count("R + C"));
  EXPECT_TRUE(all.count("R1 + R2 + C"));
  EXPECT_TRUE(all.count("R1 | (R2 + C)"));
}

TEST(Enumeration, LabelledNamesAreFixedByTheContent) {
  const auto list = list_networks({2, 0, 1}, [] {
    EnumerationOptions o;
    o.labelled = true;
    return o;
  }());
  EXPECT_EQ(list.size(), 17u);
  EXPECT_EQ(texts(list)[0], "R1");
  EXPECT_EQ(texts(list)[1], "R2");
  EXPECT_EQ(texts(list)[2], "C");
  std::set<std::string> all;
  for (const auto& t : texts(list)) all.insert(t);
  EXPECT_TRUE(all.count("R2 + C"));
  EXPECT_TRUE(all.count("R1 | (R2 + C)"));
  EXPECT_TRUE(all.count("R2 | (R1 + C)"));
}

TEST(Enumeration, StreamedCountEqualsTheClosedCount) {
  for (const Complexity m :
       {Complexity{1, 1, 1}, Complexity{3, 0, 2}, Complexity{2, 2, 2}, Complexity{0, 4, 1}}) {
    for (EnumerationMode mode : {EnumerationMode::UpTo, EnumerationMode::Exact}) {
      EnumerationOptions o;
      o.mode = mode;
      o.limit = 0;
      std::uint64_t n = 0, last = 0;
      enumerate_networks(m, o, [&](const EnumeratedNetwork& e) {
        ++n;
        EXPECT_GT(e.index, last);
        last = e.index;
      });
      EXPECT_EQ(n, count_networks(m, mode)) << m.to_string() << " " << to_string(mode);
    }
  }
}

TEST(Enumeration, IdOrderIsSizeThenContentThenOperandsThenType) {
  const auto list = list_networks({2, 1, 0});
  std::vector<std::string> want = {"R", "I", "R1 + R2", "R1 | R2", "R + I", "R | I"};
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(list[i].network.to_string(), want[i]);
  for (size_t i = 1; i < list.size(); ++i) {
    EXPECT_LE(list[i - 1].network.size(), list[i].network.size());
  }
}

TEST(Enumeration, OutputIsDeterministic) {
  const auto a = texts(list_networks({2, 2, 1}));
  const auto b = texts(list_networks({2, 2, 1}));
  EXPECT_EQ(a, b);
}

TEST(Enumeration, LimitErrorGivesTheCountAndHowToRaiseIt) {
  EnumerationOptions o;
  o.limit = 100;
  try {
    list_networks({3, 3, 0}, o);
    FAIL() << "no error";
  } catch (const OutputLimitError& e) {
    const std::uint64_t n = count_networks({3, 3, 0}, EnumerationMode::UpTo);
    EXPECT_EQ(e.count(), n);
    EXPECT_NE(std::string(e.what()).find(std::to_string(n) + " networks"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("--limit"), std::string::npos) << e.what();
  }
  o.limit = count_networks({3, 3, 0}, EnumerationMode::UpTo);
  EXPECT_NO_THROW(list_networks({3, 3, 0}, o));
}

TEST(Enumeration, DefaultLimitRejectsLargeContentBeforeGenerating) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(list_networks({3, 3, 3}), OutputLimitError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
}

TEST(Enumeration, CountingSaturatesInsteadOfOverflowing) {
  EXPECT_GT(count_networks({60, 60, 0}, EnumerationMode::UpTo), 1000000000000000000ull);
}

TEST(Enumeration, TooLargeContentIsAClearError) {
  EXPECT_THROW(count_networks({14, 0, 0}, EnumerationMode::Exact, true), ValueError);
}

// Streams all 450 705 networks of R=3,I=3,C=3 without a limit (its speed is a benchmark
// figure, docs/BENCHMARKS.md, not a test).
TEST(Enumeration, ThreeOfEachStreamsEveryNetwork) {
  EnumerationOptions o;
  o.limit = 0;
  std::uint64_t n = 0;
  enumerate_networks({3, 3, 3}, o, [&](const EnumeratedNetwork&) { ++n; });
  EXPECT_EQ(n, 450705u);
}

}  // namespace
}  // namespace hisnet
