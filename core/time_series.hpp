// A named time series: its fields defined once (name, integer or real, values per row, a
// description) over a struct of column vectors, and from that one definition written to
// HDF5, read back, appended to a result file as it grows, and broadcast over MPI.
// HDF5 layout: one dataset per field in a group (/timeseries), [rows] or [rows x width];
// an appended series uses extendible (chunked) datasets of the same names and shapes.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/h5.hpp"

namespace freecool::output {

template <class Columns>
struct Field {
  std::string_view name;
  std::variant<std::vector<double> Columns::*, std::vector<std::int64_t> Columns::*> column;
  std::string_view description = {};  // an attribute of the group, named after the field
  std::size_t width = 1;              // values per row: [rows] or [rows x width]
};

// Column-level operations the template below is made of (time_series.cpp).
namespace detail {
void write(h5::Group& group, std::string_view name, std::span<const double> values,
           std::size_t width);
void write(h5::Group& group, std::string_view name, std::span<const std::int64_t> values,
           std::size_t width);
void read(const h5::Group& group, std::string_view name, std::vector<double>& values);
void read(const h5::Group& group, std::string_view name, std::vector<std::int64_t>& values);
void broadcast(std::vector<double>& values, MPI_Comm comm, int root);
void broadcast(std::vector<std::int64_t>& values, MPI_Comm comm, int root);
template <class T>
constexpr bool integer = std::is_same_v<T, std::vector<std::int64_t>>;
}  // namespace detail

template <class Columns>
class TimeSeries {
 public:
  static constexpr std::size_t all_rows = std::numeric_limits<std::size_t>::max();

  TimeSeries(std::initializer_list<Field<Columns>> fields) : fields_(fields) {}
  std::span<const Field<Columns>> fields() const { return fields_; }

  // Rows held (those of the first field).
  std::size_t rows(const Columns& columns) const {
    const auto& first = fields_.front();
    return std::visit([&](auto member) { return (columns.*member).size(); }, first.column) /
           first.width;
  }

  // Every field as a fixed-size dataset, and the descriptions.
  void write(h5::Group& group, const Columns& columns) const {
    for (const auto& field : fields_)
      std::visit([&](auto member) { detail::write(group, field.name, columns.*member, field.width); },
                 field.column);
    describe(group);
  }

  // The descriptions, as attributes of the group named after their fields.
  void describe(h5::Group& group) const {
    for (const auto& field : fields_)
      if (!field.description.empty())
        group.attribute(std::string(field.name), std::string(field.description));
  }

  // Every field, cut to its first `rows` rows. Throws h5::Error for a missing field.
  Columns read(const h5::Group& group, std::size_t rows = all_rows) const {
    Columns columns{};
    for (const auto& field : fields_)
      std::visit(
          [&](auto member) {
            auto& values = columns.*member;
            detail::read(group, field.name, values);
            if (rows != all_rows && values.size() > rows * field.width)
              values.resize(rows * field.width);
          },
          field.column);
    return columns;
  }

  // Every field from `root` to every rank of `comm`.
  void broadcast(Columns& columns, MPI_Comm comm, int root) const {
    for (const auto& field : fields_)
      std::visit([&](auto member) { detail::broadcast(columns.*member, comm, root); },
                 field.column);
  }

 private:
  std::vector<Field<Columns>> fields_;
};

// A series written to a result file as it grows: extendible datasets, appended to at each
// append() with the rows not yet written. In a collective file (core/h5.hpp) every rank
// appends and the rows written are rank 0's.
template <class Columns>
class SeriesAppender {
 public:
  SeriesAppender() = default;

  // New, empty datasets in `group`, and the descriptions.
  static SeriesAppender create(h5::Group& group, const TimeSeries<Columns>& series) {
    SeriesAppender appender(series);
    for (const auto& field : series.fields())
      std::visit(
          [&](auto member) {
            using T = std::decay_t<decltype(std::declval<Columns&>().*member)>;
            appender.datasets_.push_back(group.create_series(std::string(field.name),
                                                             field.width, detail::integer<T>));
          },
          field.column);
    series.describe(group);
    return appender;
  }

  // The datasets of an earlier create() in `group`, cut back to their first `rows` rows (the
  // rows a checkpoint recorded). Throws h5::Error, leaving the file as it was, if a field
  // holds fewer rows.
  static SeriesAppender reopen(h5::Group& group, const TimeSeries<Columns>& series,
                               std::size_t rows) {
    SeriesAppender appender(series);
    for (const auto& field : series.fields())
      std::visit(
          [&](auto member) {
            using T = std::decay_t<decltype(std::declval<Columns&>().*member)>;
            auto dataset =
                group.open_series(std::string(field.name), field.width, detail::integer<T>);
            if (dataset.rows() < rows)
              throw h5::Error("HDF5: the series " + std::string(field.name) + " holds " +
                              std::to_string(dataset.rows()) + " rows, fewer than " +
                              std::to_string(rows));
            appender.datasets_.push_back(std::move(dataset));
          },
          field.column);
    for (auto& dataset : appender.datasets_) dataset.truncate(rows);
    appender.rows_ = rows;
    return appender;
  }

  // Writes the rows of `columns` past those already written.
  void append(const Columns& columns) {
    const std::size_t rows = series_->rows(columns);
    if (rows <= rows_) return;
    std::size_t k = 0;
    for (const auto& field : series_->fields()) {
      std::visit(
          [&](auto member) {
            const auto& values = columns.*member;
            datasets_[k].append_rows(std::span(values).subspan(rows_ * field.width,
                                                               (rows - rows_) * field.width));
          },
          field.column);
      ++k;
    }
    rows_ = rows;
  }

  std::size_t rows() const { return rows_; }

 private:
  explicit SeriesAppender(const TimeSeries<Columns>& series) : series_(&series) {}
  const TimeSeries<Columns>* series_ = nullptr;
  std::vector<h5::ExtendibleDataset> datasets_;
  std::size_t rows_ = 0;
};

}  // namespace freecool::output
