#include "gravcomp/logs/message_columns.hpp"

namespace gravcomp::logs {

std::string ColumnName::text() const {
  if (suffix) return std::string(field) + "_" + suffix;
  if (index >= 0) return std::string(field) + "_" + std::to_string(index);
  return field;
}

}  // namespace gravcomp::logs
