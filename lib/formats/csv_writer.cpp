#include "ssltool/formats/csv_writer.hpp"

namespace ssl {

bool CsvWriter::isPlain(std::string_view text) { return text.find_first_of(",\"\r\n") == std::string_view::npos; }

CsvWriter::CsvWriter(TextOutput out, std::initializer_list<CsvColumn> columns, Header header)
    : CsvWriter(std::move(out), std::span<const CsvColumn>(columns.begin(), columns.size()), header) {}

CsvWriter::CsvWriter(TextOutput out, std::span<const CsvColumn> columns, Header header)
    : out_(std::move(out)), columns_(columns.begin(), columns.end()) {
  SSL_DEMAND(!columns_.empty());
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    SSL_DEMAND(isPlain(columns_[k].name));
    const std::string_view f = columns_[k].format;
    const bool fixed = f.size() == 6 && f.substr(0, 3) == "{:." && f[3] >= '0' && f[3] <= '9' && f.substr(4) == "f}";
    fixed_decimals_.push_back(fixed ? f[3] - '0' : -1);
    if (k > 0) line_ += ',';
    line_ += columns_[k].name;
  }
  if (header == Header::kWrite) {
    endRow();
  } else {
    line_.clear();
  }
}

void CsvWriter::endRow() {
  line_ += '\n';
  out_.write(line_);
}

}  // namespace ssl
