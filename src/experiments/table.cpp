#include "experiments/table.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace cogil {

void Table::add(std::vector<Cell> row) {
  if (row.size() != columns_.size())
    throw std::logic_error("table " + id + ": a row of " + std::to_string(row.size()) +
                           " cells, not " + std::to_string(columns_.size()));
  rows_.push_back(std::move(row));
}

namespace {

std::string shortest(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::string markdown_cell(const Cell& c) {
  if (const auto* n = std::get_if<double>(&c.value)) {
    if (c.digits < 0) return shortest(*n);
    char text[48];
    std::snprintf(text, sizeof text, "%.*f", c.digits, *n);
    return text;
  }
  if (const auto* b = std::get_if<bool>(&c.value)) return *b ? "yes" : "no";
  if (const auto* s = std::get_if<std::string>(&c.value)) {
    std::string out;
    for (char ch : *s) {
      if (ch == '|') out += '\\';
      out += ch == '\n' ? ' ' : ch;
    }
    return out;
  }
  return "";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string csv_cell(const Cell& c) {
  if (const auto* n = std::get_if<double>(&c.value)) return shortest(*n);
  if (const auto* b = std::get_if<bool>(&c.value)) return *b ? "1" : "0";
  if (const auto* s = std::get_if<std::string>(&c.value)) return csv_field(*s);
  return "";
}

Json json_cell(const Cell& c) {
  if (const auto* n = std::get_if<double>(&c.value)) return *n;
  if (const auto* b = std::get_if<bool>(&c.value)) return *b;
  if (const auto* s = std::get_if<std::string>(&c.value)) return *s;
  return nullptr;
}

std::string markdown_line(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const std::string& c : cells) s += " " + c + " |";
  return s + "\n";
}

}  // namespace

std::string to_markdown(const Table& t) {
  std::string s = t.title.empty() ? "" : "## " + t.title + "\n\n";
  s += markdown_line(t.columns());
  s += "|";
  for (std::size_t i = 0; i < t.columns().size(); ++i) s += "---|";
  s += "\n";
  for (const auto& row : t.rows()) {
    std::vector<std::string> cells;
    for (const Cell& c : row) cells.push_back(markdown_cell(c));
    s += markdown_line(cells);
  }
  for (const std::string& note : t.notes) s += "\n" + note + "\n";
  return s;
}

std::string to_csv(const Table& t) {
  std::string s;
  for (std::size_t i = 0; i < t.columns().size(); ++i)
    s += (i ? "," : "") + csv_field(t.columns()[i]);
  s += "\n";
  for (const auto& row : t.rows()) {
    for (std::size_t i = 0; i < row.size(); ++i) s += (i ? "," : "") + csv_cell(row[i]);
    s += "\n";
  }
  return s;
}

Json to_json(const Table& t) {
  Json rows = Json::array();
  for (const auto& row : t.rows()) {
    Json r = Json::object();
    for (std::size_t i = 0; i < row.size(); ++i) r[t.columns()[i]] = json_cell(row[i]);
    rows.push_back(std::move(r));
  }
  return {{"id", t.id},
          {"title", t.title},
          {"columns", t.columns()},
          {"rows", rows},
          {"notes", t.notes}};
}

const Table& ExperimentReport::table(const std::string& name) const {
  for (const Table& t : tables)
    if (t.id == name) return t;
  throw std::logic_error("experiment " + id + " has no table " + name);
}

Table& ExperimentReport::table(const std::string& name) {
  return const_cast<Table&>(std::as_const(*this).table(name));
}

std::string to_markdown(const ExperimentReport& r) {
  std::string s = "# " + r.title + "\n";
  for (const Table& t : r.tables) s += "\n" + to_markdown(t);
  return s;
}

void write_tables(const ExperimentReport& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + r.id + ".md") << to_markdown(r);
  for (const Table& t : r.tables) {
    std::ofstream(dir + "/" + t.id + ".csv") << to_csv(t);
    std::ofstream(dir + "/" + t.id + ".json") << to_json(t).dump(1) << "\n";
  }
  for (const Table& t : r.figure_data) std::ofstream(dir + "/" + t.id + ".csv") << to_csv(t);
}

}  // namespace cogil
