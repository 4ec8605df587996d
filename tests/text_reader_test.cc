// The one text reader every format goes through: lines with their
// numbers, comments, tokens across lines, numbers, and the one message form "path:line: what".
#include "util/text_reader.h"

#include <gtest/gtest.h>

#include <fstream>

namespace ipvf {
namespace {

std::string Write(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

TEST(TextReaderTest, LinesSkipBlanksAndCommentsAndKeepTheirNumbers) {
  const std::string path = Write("reader_lines.txt", "# header\n\n  a b # c\r\n\t\nd\n");
  TextReader reader(path);
  ASSERT_TRUE(reader.ok());
  std::vector<std::string> t;
  ASSERT_TRUE(reader.NextLine(&t));
  EXPECT_EQ(t, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(reader.line(), 3);
  EXPECT_EQ(reader.Error("bad"), path + ":3: bad");
  ASSERT_TRUE(reader.NextLine(&t));
  EXPECT_EQ(t, (std::vector<std::string>{"d"}));
  EXPECT_EQ(reader.line(), 5);
  EXPECT_FALSE(reader.NextLine(&t));
}

TEST(TextReaderTest, WithoutCommentsAHashIsAToken) {
  TextReader::Options options;
  options.hash_comments = false;
  TextReader reader(Write("reader_hash.txt", "1 # 2\n"), options);
  std::vector<std::string> t;
  ASSERT_TRUE(reader.NextLine(&t));
  EXPECT_EQ(t, (std::vector<std::string>{"1", "#", "2"}));
}

TEST(TextReaderTest, NumbersRunAcrossLinesWithTheLineOfEachInMessages) {
  const std::string path = Write("reader_numbers.txt", "1 2\n\n3.5\nx\n");
  TextReader reader(path);
  std::string error;
  long a = 0;
  double b = 0, c = 0, d = 0;
  ASSERT_TRUE(reader.NextInteger(&a, "a", &error)) << error;
  ASSERT_TRUE(reader.NextNumber(&b, "b", &error)) << error;
  ASSERT_TRUE(reader.NextNumber(&c, "c", &error)) << error;
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2.0);
  EXPECT_EQ(c, 3.5);
  EXPECT_EQ(reader.line(), 3);
  EXPECT_FALSE(reader.AtEnd());
  EXPECT_FALSE(reader.NextNumber(&d, "d", &error));
  EXPECT_EQ(error, path + ":4: 'x' is not a number");
  EXPECT_TRUE(reader.AtEnd());
  EXPECT_FALSE(reader.NextNumber(&d, "the last value", &error));
  EXPECT_EQ(error, path + ":4: file ends early (expected the last value)");
}

TEST(TextReaderTest, NonFiniteAndNonIntegerValuesAreNamed) {
  const std::string path = Write("reader_bad_values.txt", "inf\n2.5\n");
  TextReader reader(path);
  std::string error;
  double v = 0;
  long n = 0;
  EXPECT_FALSE(reader.NextNumber(&v, "a coordinate", &error));
  EXPECT_EQ(error, path + ":1: a coordinate is NaN or Inf");
  EXPECT_FALSE(reader.NextInteger(&n, "the count", &error));
  EXPECT_EQ(error, path + ":2: the count must be an integer");
}

TEST(TextReaderTest, WholeTokensOnly) {
  double v = 0;
  long n = 0;
  EXPECT_TRUE(ParseNumber("-1.5e3", &v));
  EXPECT_EQ(v, -1500.0);
  EXPECT_FALSE(ParseNumber("0.6x", &v));
  EXPECT_FALSE(ParseNumber("", &v));
  EXPECT_TRUE(ParseInteger("-12", &n));
  EXPECT_EQ(n, -12);
  EXPECT_FALSE(ParseInteger("3.0", &n));
  EXPECT_FALSE(ParseInteger("99999999999999999999999", &n));
  double p[3];
  EXPECT_TRUE(ParseNumbers({"v", "1", "2", "3", "extra"}, 1, 3, p));
  EXPECT_EQ(p[2], 3.0);
  EXPECT_FALSE(ParseNumbers({"v", "1", "2"}, 1, 3, p));
  EXPECT_TRUE(ParseNumbers({"nan", "1"}, 0, 2, p));
  EXPECT_FALSE(ParseNumbers({"nan", "1"}, 0, 2, p, /*finite=*/true));
  EXPECT_EQ(SplitTokens(" a\tb  c \r"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(SplitTokens("  ").empty());
}

TEST(TextReaderTest, AMissingFileSaysSo) {
  const std::string path = ::testing::TempDir() + "/reader_no_such_file.txt";
  TextReader reader(path);
  EXPECT_FALSE(reader.ok());
  EXPECT_EQ(reader.OpenError(), path + ": cannot open file");
}

TEST(TextReaderTest, ABinaryBodyFollowsATextHeader) {
  TextReader::Options options;
  options.binary = true;
  options.hash_comments = false;
  const double value = 0.25;
  std::string content = "header 1\n";
  content.append(reinterpret_cast<const char*>(&value), sizeof(value));
  TextReader reader(Write("reader_binary.bin", content), options);
  std::string line;
  ASSERT_TRUE(reader.NextRawLine(&line));
  EXPECT_EQ(line, "header 1");
  double read = 0;
  reader.stream().read(reinterpret_cast<char*>(&read), sizeof(read));
  EXPECT_EQ(reader.stream().gcount(), static_cast<std::streamsize>(sizeof(read)));
  EXPECT_EQ(read, 0.25);
}

}  // namespace
}  // namespace ipvf
