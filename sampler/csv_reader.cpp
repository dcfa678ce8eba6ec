#include "sampler/csv_reader.h"

#include <charconv>
#include <cmath>

#include "core/base/file_loc.h"
#include "core/base/file_util.h"

namespace coniectura::sampler {

int CsvTable::Column(std::string_view name) const {
    for (size_t i = 0; i < header.size(); ++i) {
        if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
}

base::FileLoc CsvTable::Loc(size_t row, int col) const {
    base::FileLoc loc{file, row < lines.size() ? lines[row] : 0, 0};
    if (row < cols.size() && col >= 0 && static_cast<size_t>(col) < cols[row].size()) {
        loc.col = cols[row][static_cast<size_t>(col)];
    }
    return loc;
}

namespace {

// Splits CSV text into records, tracking the line and column of every cell
// start; each problem is one error.
class CsvScanner {
  public:
    CsvScanner(std::string_view text, std::string_view file, base::DiagnosticSink &sink)
        : text_(text), file_(file), sink_(sink) {}

    void Run() {
        while (i_ < text_.size()) {
            // Start of a cell.
            if (!recordOpen_) recordLine_ = line_;
            recordOpen_ = true;
            recordCols_.push_back(col_);
            if (text_[i_] == '"') {
                if (!QuotedCell()) return;
            } else {
                PlainCell();
            }
            if (i_ >= text_.size()) {
                EndRecord();
                return;
            }
            if (text_[i_] == ',') {
                Advance(',');
                EndCell();
                // A comma at the very end still opens an (empty) last cell.
                if (i_ >= text_.size()) {
                    recordCols_.push_back(col_);
                    EndRecord();
                }
            } else {  // '\n'
                Advance('\n');
                EndRecord();
            }
        }
    }

    void Error(int32_t line, int32_t col, std::string message) {
        sink_.Error(base::FileLoc{file_, line, col}, std::move(message));
        ++errors;
    }

    int errors = 0;
    std::vector<std::vector<std::string>> records;
    std::vector<int32_t> lines;
    std::vector<std::vector<int32_t>> cols;

  private:
    // A quoted cell and what follows its closing quote; false when the quote
    // is never closed (the rest of the text is lost).
    bool QuotedCell() {
        int32_t qLine = line_, qCol = col_;
        Advance('"');
        bool closed = false;
        while (i_ < text_.size()) {
            char c = text_[i_];
            if (c == '"') {
                if (i_ + 1 < text_.size() && text_[i_ + 1] == '"') {
                    cell_ += '"';
                    Advance(c), Advance(c);
                    continue;
                }
                Advance(c);
                closed = true;
                break;
            }
            cell_ += c;
            Advance(c);
        }
        if (!closed) {
            Error(qLine, qCol, "unterminated quoted cell (its closing '\"' is missing)");
            return false;
        }
        // After the closing quote: a comma, a line break or the end.
        if (i_ + 1 < text_.size() && text_[i_] == '\r' && text_[i_ + 1] == '\n') Advance('\r');
        if (i_ < text_.size() && text_[i_] != ',' && text_[i_] != '\n') {
            Error(line_, col_,
                  std::string("expected ',' or a line break after a quoted cell, found '") +
                      text_[i_] + "'");
            // Skip to the end of the cell and go on with the next one.
            while (i_ < text_.size() && text_[i_] != ',' && text_[i_] != '\n') Advance(text_[i_]);
        }
        return true;
    }

    void PlainCell() {
        while (i_ < text_.size() && text_[i_] != ',' && text_[i_] != '\n') {
            char c = text_[i_];
            if (c == '\r' && i_ + 1 < text_.size() && text_[i_ + 1] == '\n') {
                Advance(c);
                continue;
            }
            if (c == '"')
                Error(line_, col_, "a '\"' inside an unquoted cell (quote the whole cell)");
            cell_ += c;
            Advance(c);
        }
    }

    void Advance(char c) {
        ++i_;
        if (c == '\n')
            ++line_, col_ = 1;
        else
            ++col_;
    }
    void EndCell() {
        record_.push_back(std::move(cell_));
        cell_.clear();
    }
    void EndRecord() {
        EndCell();
        records.push_back(std::move(record_));
        lines.push_back(recordLine_);
        cols.push_back(std::move(recordCols_));
        record_.clear();
        recordCols_.clear();
        recordOpen_ = false;
    }

    std::string_view text_, file_;
    base::DiagnosticSink &sink_;
    std::vector<std::string> record_;
    std::vector<int32_t> recordCols_;
    std::string cell_;
    int32_t line_ = 1, col_ = 1;  // position of text_[i_]
    int32_t recordLine_ = 1;
    size_t i_ = 0;
    bool recordOpen_ = false;  // anything seen since the last line break
};

}  // namespace

std::optional<CsvTable> ParseCsv(std::string_view text, std::string_view file,
                                 base::DiagnosticSink &sink) {
    CsvTable t;
    t.file = base::InternFileName(file);
    CsvScanner scan(text, t.file, sink);
    scan.Run();
    if (scan.errors > 0) return std::nullopt;
    if (scan.records.empty()) {
        scan.Error(1, 1, "empty table: expected a header line");
        return std::nullopt;
    }
    t.header = std::move(scan.records.front());
    t.lines.assign(scan.lines.begin() + 1, scan.lines.end());
    t.cols.assign(std::make_move_iterator(scan.cols.begin() + 1),
                  std::make_move_iterator(scan.cols.end()));
    for (size_t r = 1; r < scan.records.size(); ++r) {
        if (scan.records[r].size() != t.header.size()) {
            scan.Error(t.lines[r - 1], 1,
                       "expected " + std::to_string(t.header.size()) +
                           " cells (as in the header), found " +
                           std::to_string(scan.records[r].size()));
        }
    }
    if (scan.errors > 0) return std::nullopt;
    t.rows.assign(std::make_move_iterator(scan.records.begin() + 1),
                  std::make_move_iterator(scan.records.end()));
    return t;
}

std::optional<CsvTable> ReadCsv(const std::string &path, base::DiagnosticSink &sink) {
    std::string reason;
    std::optional<std::string> text = base::ReadFile(path, &reason);
    if (!text) {
        sink.Error(base::FileLoc{base::InternFileName(path), 0, 0},
                   "cannot read the table: " + reason);
        return std::nullopt;
    }
    return ParseCsv(*text, path, sink);
}

std::optional<double> ParseNumber(std::string_view cell) {
    if (cell == "NaN") return std::nan("");
    if (cell == "Inf") return HUGE_VAL;
    if (cell == "-Inf") return -HUGE_VAL;
    if (cell.empty()) return std::nullopt;
    double x = 0;
    auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
    if (ec != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
    return x;
}

bool CsvCells::RequireColumns(const std::vector<std::string_view> &names) {
    bool ok = true;
    for (std::string_view n : names) {
        if (table_.Column(n) < 0) {
            sink_.Error(base::FileLoc{table_.file, 1, 1},
                        "missing column '" + std::string(n) + "' in the header");
            ok = false;
            failed_ = true;
        }
    }
    return ok;
}

int CsvCells::Col(std::string_view column) {
    return table_.Column(column);
}

void CsvCells::Error(size_t row, int col, std::string message) {
    sink_.Error(table_.Loc(row, col), std::move(message));
    failed_ = true;
}

void CsvCells::Fail(size_t row, std::string_view column, std::string message) {
    Error(row, Col(column), std::move(message));
}

const std::string &CsvCells::Text(size_t row, std::string_view column) {
    static const std::string kEmpty;
    int c = Col(column);
    return c < 0 ? kEmpty : table_.rows[row][static_cast<size_t>(c)];
}

// A whole number of type T in the cell; 0 and an error naming `what` when it
// is not one (empty, signed where T is not, out of T's range, trailing text).
template <typename T>
T CsvCells::Whole(size_t row, std::string_view column, std::string_view what) {
    int c = Col(column);
    if (c < 0) return 0;
    const std::string &s = table_.rows[row][static_cast<size_t>(c)];
    T v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
        Error(row, c,
              "expected " + std::string(what) + " in column '" + std::string(column) +
                  "', found '" + s + "'");
        return 0;
    }
    return v;
}

int64_t CsvCells::Int(size_t row, std::string_view column) {
    return Whole<int64_t>(row, column, "an integer");
}

uint64_t CsvCells::Unsigned(size_t row, std::string_view column) {
    return Whole<uint64_t>(row, column, "a non-negative integer");
}

double CsvCells::Number(size_t row, std::string_view column, bool allowEmpty, double empty) {
    int c = Col(column);
    if (c < 0) return empty;
    const std::string &s = table_.rows[row][static_cast<size_t>(c)];
    if (s.empty() && allowEmpty) return empty;
    std::optional<double> v = ParseNumber(s);
    if (!v) {
        Error(row, c,
              "expected a number in column '" + std::string(column) + "', found '" + s + "'");
        return empty;
    }
    return *v;
}

bool CsvCells::Bool(size_t row, std::string_view column) {
    int c = Col(column);
    if (c < 0) return false;
    const std::string &s = table_.rows[row][static_cast<size_t>(c)];
    if (s == "true") return true;
    if (s != "false") {
        Error(row, c,
              "expected true or false in column '" + std::string(column) + "', found '" + s + "'");
    }
    return false;
}

}  // namespace coniectura::sampler
