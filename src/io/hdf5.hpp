// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A thin RAII layer over HDF5's C API: handles that close once, writers that throw IoError.

#include "io/io_error.hpp"

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace strider::io::hdf5 {

// The chunks of tables and other extendible datasets, which grow by appends: each append
// reads, inflates, deflates and writes the last chunk again, so they are kept small.
inline constexpr std::size_t extendible_chunk_bytes = 4 * 1024;

// Owns one HDF5 identifier and closes it once with `Close`; move-only.
template <herr_t (*Close)(hid_t)>
class Handle {
public:
    Handle() = default;
    explicit Handle(hid_t id) noexcept : id_(id) {}
    ~Handle() { reset(); }
    Handle(Handle&& other) noexcept : id_(other.release()) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = other.release();
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    hid_t get() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ >= 0; }
    hid_t release() noexcept { return std::exchange(id_, H5I_INVALID_HID); }
    // Errors on close are dropped here: File::close reports the one that matters.
    void reset() noexcept {
        if (id_ >= 0) {
            Close(id_);
            id_ = H5I_INVALID_HID;
        }
    }

private:
    hid_t id_ = H5I_INVALID_HID;
};

using FileHandle = Handle<H5Fclose>;
using GroupHandle = Handle<H5Gclose>;
using DatasetHandle = Handle<H5Dclose>;
using DataspaceHandle = Handle<H5Sclose>;
using DatatypeHandle = Handle<H5Tclose>; // only for types made by H5Tcopy/H5Tcreate
using AttributeHandle = Handle<H5Aclose>;
using PropertyListHandle = Handle<H5Pclose>;

// Where an object is, for messages: the file as the user named it and the path inside.
struct Location {
    std::string file;
    std::string path; // "/", "/observables/pelvis/value"
};

// Throws IoError "cannot VERB FILE: PATH: what: HDF5's reason", then clears HDF5's error stack.
[[noreturn]] void fail(std::string_view verb, const Location& where, std::string_view what);

// Turns off HDF5's printing of its error stack (this thread); failures become IoError.
void quiet_errors();

// The HDF5 types of a C++ element type: in memory and in the file (little-endian).
template <class T>
struct TypeOf;
template <>
struct TypeOf<double> {
    static hid_t memory() { return H5T_NATIVE_DOUBLE; }
    static hid_t file() { return H5T_IEEE_F64LE; }
};
template <>
struct TypeOf<std::int64_t> {
    static hid_t memory() { return H5T_NATIVE_INT64; }
    static hid_t file() { return H5T_STD_I64LE; }
};
template <>
struct TypeOf<std::uint64_t> {
    static hid_t memory() { return H5T_NATIVE_UINT64; }
    static hid_t file() { return H5T_STD_U64LE; }
};
template <>
struct TypeOf<std::uint8_t> {
    static hid_t memory() { return H5T_NATIVE_UINT8; }
    static hid_t file() { return H5T_STD_U8LE; }
};

// True when `path` is a readable HDF5 file (false for a missing or other file).
bool is_hdf5(const std::filesystem::path& path);

// The row type of a table (a compound dataset): fields of a C++ row struct at their
// offsets in memory, stored packed and little-endian in the file. HDF5 matches
// fields by name when reading, so a reader needs only the fields it knows.
class CompoundType {
public:
    explicit CompoundType(std::size_t row_size);

    // A numeric field: a member of type T at `offset` in the row.
    template <class T>
    CompoundType& field(std::string_view name, std::size_t offset) {
        return add(name, offset, TypeOf<T>::memory(), TypeOf<T>::file());
    }
    // A variable-length UTF-8 string field: a `const char*` member (null reads as "").
    CompoundType& string_field(std::string_view name, std::size_t offset);

    hid_t memory() const { return memory_.get(); }
    hid_t file() const { return file_.get(); }
    std::size_t row_size() const { return row_size_; }
    const std::vector<std::string>& names() const { return names_; }
    bool has_strings() const { return has_strings_; }

private:
    CompoundType& add(std::string_view name, std::size_t offset, hid_t memory_type,
                      hid_t file_type);

    std::size_t row_size_;
    std::size_t file_size_ = 0;
    DatatypeHandle memory_;
    DatatypeHandle file_;
    std::vector<std::string> names_;
    bool has_strings_ = false;
};

namespace detail {
void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::string_view value);
void write_attribute(hid_t object, const Location& where, std::string_view name, double value);
void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::int64_t value);
void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::uint64_t value);
void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::span<const std::int64_t> values);
void write_attribute(hid_t object, const Location& where, std::string_view name,
                     const std::vector<std::string>& values);

bool has_attribute(hid_t object, const Location& where, std::string_view name);
std::string read_string_attribute(hid_t object, const Location& where, std::string_view name);
std::vector<std::string> read_strings_attribute(hid_t object, const Location& where,
                                                std::string_view name);
void read_scalar_attribute(hid_t object, const Location& where, std::string_view name,
                           hid_t memory_type, void* value);
} // namespace detail

// Attributes, shared by groups and datasets (`Self` has id() and where()).
template <class Self>
class HasAttributes {
public:
    // Scalar attributes; a string is stored as variable-length UTF-8 (h5py reads a str).
    void write_attribute(std::string_view name, std::string_view value) const {
        detail::write_attribute(self().id(), self().where(), name, value);
    }
    void write_attribute(std::string_view name, double value) const {
        detail::write_attribute(self().id(), self().where(), name, value);
    }
    void write_attribute(std::string_view name, std::int64_t value) const {
        detail::write_attribute(self().id(), self().where(), name, value);
    }
    void write_attribute(std::string_view name, std::uint64_t value) const {
        detail::write_attribute(self().id(), self().where(), name, value);
    }
    // A 1-D integer attribute, e.g. H5MD's version = [1, 1].
    void write_attribute(std::string_view name, std::span<const std::int64_t> values) const {
        detail::write_attribute(self().id(), self().where(), name, values);
    }
    // A 1-D attribute of variable-length UTF-8 strings (h5py reads an array of str).
    void write_attribute(std::string_view name, const std::vector<std::string>& values) const {
        detail::write_attribute(self().id(), self().where(), name, values);
    }

    bool has_attribute(std::string_view name) const {
        return detail::has_attribute(self().id(), self().where(), name);
    }
    // Reading throws IoError naming the object and attribute when it is missing or of
    // another kind. A string may be variable-length or fixed-size.
    std::string read_string_attribute(std::string_view name) const {
        return detail::read_string_attribute(self().id(), self().where(), name);
    }
    std::vector<std::string> read_strings_attribute(std::string_view name) const {
        return detail::read_strings_attribute(self().id(), self().where(), name);
    }
    // A scalar numeric attribute, converted to T (double, std::int64_t, std::uint64_t).
    template <class T>
    T read_attribute(std::string_view name) const {
        T value{};
        detail::read_scalar_attribute(self().id(), self().where(), name, TypeOf<T>::memory(),
                                      &value);
        return value;
    }

private:
    const Self& self() const { return static_cast<const Self&>(*this); }
};

class Dataset : public HasAttributes<Dataset> {
public:
    Dataset(DatasetHandle handle, Location where)
        : handle_(std::move(handle)), where_(std::move(where)) {}

    hid_t id() const { return handle_.get(); }
    const Location& where() const { return where_; }

    // Appends rows to an extendible dataset (its first dimension unlimited): `values`
    // holds whole rows, everything under one first index. Throws IoError.
    template <class T>
    void append(std::span<const T> values) const {
        append(TypeOf<T>::memory(), values.data(), values.size());
    }
    // Appends `count` rows of `type` to a table.
    void append_rows(const CompoundType& type, const void* rows, std::size_t count) const;
    // Writes the fields of `fields` (a row type with some of the table's fields) into the
    // rows at `indices`, from `values` (one row of `fields` per index); the other fields
    // keep what they held.
    void write_fields_at(const CompoundType& fields, std::span<const hsize_t> indices,
                         const void* values) const;

private:
    void append(hid_t memory_type, const void* data, std::size_t count) const;

    DatasetHandle handle_;
    Location where_;
};

class Group : public HasAttributes<Group> {
public:
    // Whether a dataset can grow by appends, and then whether its chunks are compressed.
    enum class Growth { none, compressed, plain };

    Group(GroupHandle handle, Location where)
        : handle_(std::move(handle)), where_(std::move(where)) {}

    hid_t id() const { return handle_.get(); }
    const Location& where() const { return where_; }

    Group create_group(std::string_view name) const;
    Group open_group(std::string_view name) const;

    // A dataset of shape `dims` (1-D to 3-D, row-major) holding `values`, written at once.
    // Large ones are chunked along the first dimension and compressed (shuffle + deflate);
    // small ones are contiguous.
    template <class T>
    Dataset write_dataset(std::string_view name, std::span<const T> values,
                          const std::vector<hsize_t>& dims) const {
        return write_dataset(name, TypeOf<T>::memory(), TypeOf<T>::file(), sizeof(T), values.data(),
                             values.size(), dims);
    }

    // As write_dataset, but always chunked and extendible along the first dimension
    // (Dataset::append), whatever its size; compressed unless `compress` is false (an
    // append recompresses the last chunk: not worth it for a small dataset that grows
    // often).
    template <class T>
    Dataset write_extendible(std::string_view name, std::span<const T> values,
                             const std::vector<hsize_t>& dims, bool compress = true) const {
        return write_dataset(name, TypeOf<T>::memory(), TypeOf<T>::file(), sizeof(T), values.data(),
                             values.size(), dims, compress ? Growth::compressed : Growth::plain);
    }

    // Opens dataset `name` for appending or writing; IoError when it is missing.
    Dataset open_dataset(std::string_view name) const;
    // Removes link `name` (a group or dataset) from this group; its space is reused.
    void remove(std::string_view name) const;

    // A 1-D dataset of variable-length UTF-8 strings.
    Dataset write_strings(std::string_view name, const std::vector<std::string>& values) const;

    // A table: `count` rows of `type` from `rows`, in a 1-D dataset that is chunked,
    // extendible (unlimited length) and compressed (shuffle + deflate).
    Dataset write_table(std::string_view name, const CompoundType& type, const void* rows,
                        std::size_t count) const;

    // Whether a link (group or dataset) `name` exists here.
    bool has(std::string_view name) const;

    // A whole numeric dataset, converted to T; `dims` receives its shape.
    template <class T>
    std::vector<T> read_dataset(std::string_view name, std::vector<hsize_t>& dims) const {
        dims = dataset_dims(name);
        hsize_t total = 1;
        for (const hsize_t d : dims) {
            total *= d;
        }
        std::vector<T> values(static_cast<std::size_t>(total));
        read_dataset(name, TypeOf<T>::memory(), values.data(), values.size());
        return values;
    }

    // A 1-D dataset of variable-length strings (as write_strings writes them); throws
    // IoError when it is missing or holds anything else.
    std::vector<std::string> read_strings(std::string_view name) const;

    // Whether table `name` (a compound dataset) has a field called `field`; throws
    // IoError when `name` is not a table.
    bool table_has_field(std::string_view name, std::string_view field) const;

    // Reads table `name` into rows of `type` (a Row per row, as the type describes it)
    // and calls `visit(row)` for each while its strings are alive; they are freed after.
    // Throws IoError when the table lacks a field of `type`.
    template <class Row, class Visit>
    void read_table(std::string_view name, const CompoundType& type, Visit&& visit) const {
        static_assert(std::is_trivially_copyable_v<Row>);
        if (sizeof(Row) != type.row_size()) {
            throw std::invalid_argument("hdf5::Group::read_table: Row does not match the type");
        }
        std::vector<Row> rows(table_rows(name, type));
        const VlenGuard guard(type, rows.data(), rows.size());
        read_table_rows(name, type, rows.data(), rows.size());
        for (const Row& row : rows) {
            visit(row);
        }
    }

private:
    // Frees the strings HDF5 allocated while reading rows, also when a visit throws.
    class VlenGuard {
    public:
        VlenGuard(const CompoundType& type, void* rows, std::size_t count)
            : type_(type), rows_(rows), count_(count) {}
        ~VlenGuard();
        VlenGuard(const VlenGuard&) = delete;
        VlenGuard& operator=(const VlenGuard&) = delete;

    private:
        const CompoundType& type_;
        void* rows_;
        std::size_t count_;
    };

    Dataset write_dataset(std::string_view name, hid_t memory_type, hid_t file_type,
                          std::size_t element_size, const void* data, std::size_t count,
                          const std::vector<hsize_t>& dims, Growth growth = Growth::none) const;
    std::vector<hsize_t> dataset_dims(std::string_view name) const;
    void read_dataset(std::string_view name, hid_t memory_type, void* data,
                      std::size_t count) const;
    // The number of rows of table `name`, after checking it has every field of `type`.
    std::size_t table_rows(std::string_view name, const CompoundType& type) const;
    void read_table_rows(std::string_view name, const CompoundType& type, void* rows,
                         std::size_t count) const;
    Location child(std::string_view name) const;

    GroupHandle handle_;
    Location where_;
};

class File {
public:
    // Creates `path`, replacing a file there. Messages name the file as `shown_as`
    // (default: `path`), e.g. the final name of a file first written under a temporary one.
    // `keep_free_space`: for a file that will be updated in place, HDF5 keeps what its
    // updates free (rewritten chunks, attributes) across opens and reuses it, instead of
    // the file growing by it at every update. (Such a file cannot be made in memory:
    // create_in_memory's image of it does not open.)
    static File create(const std::filesystem::path& path, std::string shown_as = {},
                       bool keep_free_space = false);
    // A new file that lives in memory only (HDF5's core driver without a backing store):
    // the caller writes image() out itself. HDF5 then never writes to a disk, so a full
    // disk is an error of the caller's write, not a close that fails half-way (after
    // which HDF5 1.10 keeps a freed file's id and crashes at exit when it closes it).
    static File create_in_memory(std::string shown_as);
    // Opens an existing file read-only.
    static File open(const std::filesystem::path& path);
    // Opens an existing file for reading and writing; messages name it as `shown_as`.
    static File open_for_update(const std::filesystem::path& path, std::string shown_as);

    // The whole file as bytes, as it would be on disk (flushed first).
    std::string image() const;

    const std::string& name() const { return name_; }
    hid_t id() const { return handle_.get(); }
    Group root() const;

    // Closes the file now, throwing IoError when HDF5 cannot finish it (or when an
    // object in it is still open); the destructor closes silently.
    void close();

private:
    File(FileHandle handle, std::string name)
        : handle_(std::move(handle)), name_(std::move(name)) {}

    FileHandle handle_;
    std::string name_;
};

} // namespace strider::io::hdf5
