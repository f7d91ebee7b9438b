// The table type's writers (experiments/table.h) and the printed numbers' validation.
#include "experiments/table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "core/test/cli_run.h"
#include "experiments/printed.h"

namespace cogil {
namespace {

// RFC 4180: fields split at commas outside quotes, "" inside quotes is one quote.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted && c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
      rows.back().back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (!quoted && c == ',') {
      rows.back().emplace_back();
    } else if (!quoted && c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back() == std::vector<std::string>(1)) rows.pop_back();
  return rows;
}

Table sample() {
  Table t("sample", "A sample", {"name", "value", "ok", "blank"});
  t.add({"plain", 1.5, true, {}});
  t.add({"with, a comma and a \"quote\"", Cell(2.26, 1), false, {}});
  t.add({"a | pipe\nand a line", -3, true, "x"});
  return t;
}

TEST(Table, CsvQuotingRoundTrips) {
  const Table t = sample();
  const auto rows = parse_csv(to_csv(t));
  ASSERT_EQ(rows.size(), 1 + t.rows().size());
  EXPECT_EQ(rows[0], t.columns());
  EXPECT_EQ(rows[2][0], "with, a comma and a \"quote\"");
  EXPECT_EQ(rows[3][0], "a | pipe\nand a line");
  for (const auto& row : rows) EXPECT_EQ(row.size(), t.columns().size());
  EXPECT_EQ(rows[1][1], "1.5");
  EXPECT_EQ(rows[2][1], "2.26");  // every digit, whatever Markdown shows
  EXPECT_EQ(rows[1][2], "1");
  EXPECT_EQ(rows[2][2], "0");
  EXPECT_EQ(rows[1][3], "");
}

TEST(Table, MarkdownHasAHeaderARuleAndALinePerRow) {
  Table t = sample();
  t.title.clear();
  const std::string md = to_markdown(t);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), static_cast<long>(2 + t.rows().size()));
  EXPECT_EQ(md.substr(0, md.find('\n')), "| name | value | ok | blank |");
  EXPECT_NE(md.find("\n|---|---|---|---|\n"), std::string::npos);
  EXPECT_NE(md.find("| with, a comma and a \"quote\" | 2.3 | no |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("a \\| pipe and a line"), std::string::npos) << md;
  t.title = "Heading";
  t.notes = {"A note."};
  EXPECT_EQ(to_markdown(t).rfind("## Heading\n\n", 0), 0u);
  EXPECT_NE(to_markdown(t).find("\nA note.\n"), std::string::npos);
}

TEST(Table, JsonHasAnObjectPerRowKeyedByTheColumns) {
  const Table t = sample();
  const Json j = to_json(t);
  EXPECT_EQ(j["id"], "sample");
  ASSERT_EQ(j["rows"].size(), t.rows().size());
  for (const Json& row : j["rows"]) {
    ASSERT_EQ(row.size(), t.columns().size());
    for (const std::string& c : t.columns()) EXPECT_TRUE(row.contains(c)) << c;
  }
  EXPECT_EQ(j["rows"][1]["name"], "with, a comma and a \"quote\"");
  EXPECT_EQ(j["rows"][1]["value"], 2.26);
  EXPECT_EQ(j["rows"][0]["ok"], true);
  EXPECT_TRUE(j["rows"][0]["blank"].is_null());
}

TEST(Table, ARowOfTheWrongWidthIsAProgrammingError) {
  Table t = sample();
  EXPECT_THROW(t.add({"too", "few"}), std::logic_error);
  EXPECT_THROW(t.add({1, 2, 3, 4, 5}), std::logic_error);
  EXPECT_EQ(t.rows().size(), 3u);
}

TEST(Table, AReportWritesItsMarkdownAndEachTablesCsv) {
  test::TempDir dir("table_report");
  ExperimentReport r{"x", "Experiment X"};
  r.tables = {sample(), Table("x_more", "", {"a"})};
  write_tables(r, dir / "out");
  EXPECT_EQ(test::slurp(dir / "out/x.md"), to_markdown(r));
  EXPECT_EQ(test::slurp(dir / "out/sample.csv"), to_csv(r.tables[0]));
  EXPECT_EQ(test::slurp(dir / "out/x_more.csv"), "a\n");
  EXPECT_THROW(r.table("none"), std::logic_error);
}

TEST(Table, FigureDataIsWrittenAsCsvOnlyAndLeftOutOfTheMarkdown) {
  test::TempDir dir("table_figure_data");
  ExperimentReport r{"x", "Experiment X"};
  r.tables = {sample()};
  const std::string markdown = to_markdown(r);
  r.figure_data = {Table("x_path", "", {"t", "x"})};
  r.figure_data[0].add({0.5, 1});
  write_tables(r, dir / "out");
  EXPECT_EQ(test::slurp(dir / "out/x_path.csv"), "t,x\n0.5,1\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out/x_path.json"));
  EXPECT_EQ(test::slurp(dir / "out/x.md"), markdown);
}

TEST(PrintedNumbers, TheBundledFileIsComplete) {
  const PrintedNumbers& p = printed();
  EXPECT_EQ(p.tables25_26.size(), 7u);
  EXPECT_EQ(p.table15.size(), 8u);
  EXPECT_DOUBLE_EQ(p.table15_average[0], 3.38);
  EXPECT_DOUBLE_EQ(p.table17_criterion, 0.02);
}

TEST(PrintedNumbers, AMissingKeyIsAnInputErrorNamingTheFileAndTheKey) {
  test::TempDir dir("printed_missing");
  Json j = read_json_file(data_path("experiments/printed.json"));
  j["table17"].erase("criterion");
  const std::string file = dir / "printed.json";
  test::write_file(file, j.dump());
  try {
    read_printed(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find("table17.criterion"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cogil
