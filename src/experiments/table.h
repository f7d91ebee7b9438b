// experiments: the one table type of every experiment, written as Markdown, CSV (RFC 4180) and
// JSON.
#pragma once

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/json_field.h"

namespace cogil {

// A number (shown with `digits` decimals in Markdown, -1: as few as round-trip; CSV and JSON keep
// every digit), a text, a yes/no (1/0 in CSV), or blank.
struct Cell {
  std::variant<std::monostate, std::string, double, bool> value;
  int digits = -1;

  Cell() = default;
  Cell(std::string text) : value(std::move(text)) {}
  Cell(const char* text) : value(std::string(text)) {}
  Cell(bool yes) : value(yes) {}
  template <typename T>
  requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) Cell(T number, int decimals = -1)
      : value(static_cast<double>(number)), digits(decimals) {}
};

class Table {
 public:
  Table(std::string id, std::string title, std::vector<std::string> columns)
      : id(std::move(id)), title(std::move(title)), columns_(std::move(columns)) {}

  std::string id;                  // the file name: <dir>/<id>.csv
  std::string title;               // a Markdown heading, none when empty
  std::vector<std::string> notes;  // Markdown paragraphs after the table

  // A row of as many cells as there are columns; any other width is a programming error
  // (std::logic_error).
  void add(std::vector<Cell> row);
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<Cell>> rows_;
};

std::string to_markdown(const Table& table);  // [## title, blank,] header, rule, a line per row
std::string to_csv(const Table& table);       // header and a line per row, CRLF-free
Json to_json(const Table& table);  // {id, title, columns, rows: [{column: value}], notes}

// What an experiment gives: its tables (the first one's id is the experiment's), a record per case
// and a summary (`cogil experiment --json` prints `rows` and `summary`).
struct ExperimentReport {
  ExperimentReport(std::string id, std::string title)
      : id(std::move(id)), title(std::move(title)) {}

  std::string id;
  std::string title;
  std::vector<Table> tables;
  // What the figures of tools/figures/ are drawn from (a row per sample of a path, say): written as
  // CSV only, not in the Markdown.
  std::vector<Table> figure_data;
  Json rows = Json::array();
  Json summary = Json::object();

  Table& table(const std::string& id);  // std::logic_error when there is none
  const Table& table(const std::string& id) const;
};

std::string to_markdown(const ExperimentReport& report);  // # title, then each table

// Writes <dir>/<report id>.md, <dir>/<table id>.csv and .json for each table, and
// <dir>/<table id>.csv for each table of figure data.
void write_tables(const ExperimentReport& report, const std::string& dir);

}  // namespace cogil
