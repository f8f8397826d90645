#include "ssltool/formats/csv_writer.hpp"

namespace ssl {

bool CsvWriter::isPlain(std::string_view text) { return text.find_first_of(",\"\r\n") == std::string_view::npos; }

CsvWriter::CsvWriter(TextOutput out, std::initializer_list<CsvColumn> columns)
    : out_(std::move(out)), columns_(columns) {
  SSL_DEMAND(!columns_.empty());
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    SSL_DEMAND(isPlain(columns_[k].name));
    if (k > 0) line_ += ',';
    line_ += columns_[k].name;
  }
  endRow();
}

void CsvWriter::endRow() {
  line_ += '\n';
  out_.write(line_);
}

}  // namespace ssl
