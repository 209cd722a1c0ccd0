// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The RAII layer over HDF5: files, groups, attributes and datasets, each failure an IoError.

#include "io/hdf5.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace strider::io::hdf5 {
namespace {

// Datasets smaller than this are contiguous: compressing them saves nothing.
constexpr std::size_t compress_from_bytes = 16 * 1024;
// Chunks of about this size keep deflate effective and fit HDF5's 1 MiB chunk cache.
constexpr std::size_t chunk_bytes = 256 * 1024;

// Frees the variable-length data HDF5 allocated while reading `buffer`.
void vlen_reclaim(hid_t type, hid_t space, void* buffer) {
#if H5_VERSION_GE(1, 12, 0)
    H5Treclaim(type, space, H5P_DEFAULT, buffer);
#else
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, buffer);
#endif
}

// The most specific message on HDF5's error stack, then the stack cleared.
std::string hdf5_reason() {
    std::string desc;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned, const H5E_error2_t* error, void* data) -> herr_t {
            auto* out = static_cast<std::string*>(data);
            if (out->empty() && error->desc != nullptr) {
                *out = error->desc;
            }
            return 0;
        },
        &desc);
    H5Eclear2(H5E_DEFAULT);
    // The file driver quotes the system's reason: "... error message = 'No such file or
    // directory', ..."; that is the part a user can act on.
    const std::string marker = "error message = '";
    if (const auto at = desc.find(marker); at != std::string::npos) {
        const auto begin = at + marker.size();
        if (const auto end = desc.find('\'', begin); end != std::string::npos) {
            return desc.substr(begin, end - begin);
        }
    }
    return desc;
}

// A variable-length UTF-8 string type, what h5py reads as str.
DatatypeHandle utf8_string_type(const Location& where) {
    DatatypeHandle type(H5Tcopy(H5T_C_S1));
    if (!type || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
        H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
        fail("write", where, "make a string type");
    }
    return type;
}

std::string attribute_what(std::string_view name) {
    return "attribute '" + std::string(name) + "'";
}

// Creates attribute `name` on `object` and writes `data` (of `memory_type`) into it.
void write_attribute_data(hid_t object, const Location& where, std::string_view name,
                          hid_t file_type, hid_t memory_type, hid_t space, const void* data) {
    const std::string what = attribute_what(name);
    const std::string text(name);
    // Writing an attribute again replaces it (a file updated in place).
    const htri_t exists = H5Aexists(object, text.c_str());
    if (exists < 0 || (exists > 0 && H5Adelete(object, text.c_str()) < 0)) {
        fail("write", where, what);
    }
    AttributeHandle attribute(
        H5Acreate2(object, text.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT));
    if (!attribute) {
        fail("write", where, what);
    }
    if (H5Awrite(attribute.get(), memory_type, data) < 0) {
        fail("write", where, what);
    }
}

template <class T>
void write_scalar_attribute(hid_t object, const Location& where, std::string_view name, T value) {
    DataspaceHandle space(H5Screate(H5S_SCALAR));
    if (!space) {
        fail("write", where, attribute_what(name));
    }
    write_attribute_data(object, where, name, TypeOf<T>::file(), TypeOf<T>::memory(), space.get(),
                         &value);
}

// Opens attribute `name` of `object` for reading; IoError when it is missing.
AttributeHandle open_attribute(hid_t object, const Location& where, std::string_view name) {
    const std::string text(name);
    const htri_t exists = H5Aexists(object, text.c_str());
    if (exists == 0) {
        H5Eclear2(H5E_DEFAULT);
        throw IoError("cannot read " + where.file + ": " + where.path + ": no " +
                      attribute_what(name));
    }
    AttributeHandle attribute(exists > 0 ? H5Aopen(object, text.c_str(), H5P_DEFAULT)
                                         : H5I_INVALID_HID);
    if (!attribute) {
        fail("read", where, attribute_what(name));
    }
    return attribute;
}

// The strings of a string attribute (scalar: one), variable-length or fixed-size.
std::vector<std::string> read_string_values(hid_t object, const Location& where,
                                            std::string_view name) {
    const std::string what = attribute_what(name);
    const AttributeHandle attribute = open_attribute(object, where, name);
    const DatatypeHandle type(H5Aget_type(attribute.get()));
    const DataspaceHandle space(H5Aget_space(attribute.get()));
    if (!type || !space) {
        fail("read", where, what);
    }
    if (H5Tget_class(type.get()) != H5T_STRING) {
        throw IoError("cannot read " + where.file + ": " + where.path + ": " + what +
                      " is not a string");
    }
    const hssize_t points = H5Sget_simple_extent_npoints(space.get());
    if (points < 0) {
        fail("read", where, what);
    }
    const auto count = static_cast<std::size_t>(points);
    std::vector<std::string> out;
    out.reserve(count);
    if (H5Tis_variable_str(type.get()) > 0) {
        // Read in the file's own character set: HDF5 does not convert ASCII to UTF-8.
        std::vector<char*> pointers(count, nullptr);
        if (count > 0 && H5Aread(attribute.get(), type.get(), pointers.data()) < 0) {
            fail("read", where, what);
        }
        for (char* pointer : pointers) {
            out.emplace_back(pointer != nullptr ? pointer : "");
        }
        if (count > 0) {
            vlen_reclaim(type.get(), space.get(), pointers.data());
        }
    } else {
        const std::size_t size = H5Tget_size(type.get());
        std::vector<char> buffer(size * count + 1, '\0');
        if (count > 0 && H5Aread(attribute.get(), type.get(), buffer.data()) < 0) {
            fail("read", where, what);
        }
        for (std::size_t i = 0; i < count; ++i) {
            const char* begin = buffer.data() + i * size;
            // Fixed-size strings may be padded with NULs or spaces; a NUL ends the text.
            out.emplace_back(begin, std::find(begin, begin + size, '\0'));
        }
    }
    return out;
}

} // namespace

bool is_hdf5(const std::filesystem::path& path) {
    quiet_errors();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return false;
    }
#if H5_VERSION_GE(1, 12, 0)
    const htri_t result = H5Fis_accessible(path.c_str(), H5P_DEFAULT);
#else
    const htri_t result = H5Fis_hdf5(path.c_str());
#endif
    H5Eclear2(H5E_DEFAULT);
    return result > 0;
}

CompoundType::CompoundType(std::size_t row_size)
    : row_size_(row_size), memory_(H5Tcreate(H5T_COMPOUND, row_size)),
      file_(H5Tcreate(H5T_COMPOUND, 1)) {
    if (!memory_ || !file_) {
        throw IoError("cannot make an HDF5 compound type");
    }
}

CompoundType& CompoundType::add(std::string_view name, std::size_t offset, hid_t memory_type,
                                hid_t file_type) {
    const std::string text(name);
    const std::size_t size = H5Tget_size(file_type);
    // The file type grows by each field: packed, in the order the fields are added.
    if (size == 0 || offset + H5Tget_size(memory_type) > row_size_ ||
        H5Tinsert(memory_.get(), text.c_str(), offset, memory_type) < 0 ||
        H5Tset_size(file_.get(), file_size_ + size) < 0 ||
        H5Tinsert(file_.get(), text.c_str(), file_size_, file_type) < 0) {
        throw IoError("cannot add field '" + text + "' to an HDF5 compound type");
    }
    file_size_ += size;
    names_.push_back(text);
    return *this;
}

CompoundType& CompoundType::string_field(std::string_view name, std::size_t offset) {
    const DatatypeHandle type = utf8_string_type({"(compound type)", std::string(name)});
    has_strings_ = true;
    return add(name, offset, type.get(), type.get());
}

void fail(std::string_view verb, const Location& where, std::string_view what) {
    std::string message = "cannot " + std::string(verb) + " " + where.file;
    if (!where.path.empty()) {
        message += ": " + where.path;
    }
    if (!what.empty()) {
        message += ": " + std::string(what);
    }
    if (const std::string reason = hdf5_reason(); !reason.empty()) {
        message += ": " + reason;
    }
    throw IoError(message);
}

void quiet_errors() {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

namespace detail {

void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::string_view value) {
    const DatatypeHandle type = utf8_string_type(where);
    DataspaceHandle space(H5Screate(H5S_SCALAR));
    if (!space) {
        fail("write", where, attribute_what(name));
    }
    const std::string text(value);
    const char* pointer = text.c_str();
    write_attribute_data(object, where, name, type.get(), type.get(), space.get(), &pointer);
}

void write_attribute(hid_t object, const Location& where, std::string_view name, double value) {
    write_scalar_attribute(object, where, name, value);
}

void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::int64_t value) {
    write_scalar_attribute(object, where, name, value);
}

void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::uint64_t value) {
    write_scalar_attribute(object, where, name, value);
}

void write_attribute(hid_t object, const Location& where, std::string_view name,
                     const std::vector<std::string>& values) {
    const DatatypeHandle type = utf8_string_type(where);
    const hsize_t size = values.size();
    DataspaceHandle space(H5Screate_simple(1, &size, nullptr));
    if (!space) {
        fail("write", where, attribute_what(name));
    }
    std::vector<const char*> pointers;
    pointers.reserve(values.size());
    for (const std::string& value : values) {
        pointers.push_back(value.c_str());
    }
    // HDF5 reads no buffer for an empty attribute, but wants one that is not null.
    const char* none = "";
    write_attribute_data(object, where, name, type.get(), type.get(), space.get(),
                         pointers.empty() ? &none : pointers.data());
}

bool has_attribute(hid_t object, const Location& where, std::string_view name) {
    const htri_t exists = H5Aexists(object, std::string(name).c_str());
    if (exists < 0) {
        fail("read", where, attribute_what(name));
    }
    return exists > 0;
}

std::string read_string_attribute(hid_t object, const Location& where, std::string_view name) {
    std::vector<std::string> values = read_string_values(object, where, name);
    if (values.size() != 1) {
        throw IoError("cannot read " + where.file + ": " + where.path + ": " +
                      attribute_what(name) + " is not a single string");
    }
    return std::move(values.front());
}

std::vector<std::string> read_strings_attribute(hid_t object, const Location& where,
                                                std::string_view name) {
    return read_string_values(object, where, name);
}

void read_scalar_attribute(hid_t object, const Location& where, std::string_view name,
                           hid_t memory_type, void* value) {
    const std::string what = attribute_what(name);
    const AttributeHandle attribute = open_attribute(object, where, name);
    const DatatypeHandle type(H5Aget_type(attribute.get()));
    const DataspaceHandle space(H5Aget_space(attribute.get()));
    if (!type || !space) {
        fail("read", where, what);
    }
    const H5T_class_t type_class = H5Tget_class(type.get());
    if ((type_class != H5T_INTEGER && type_class != H5T_FLOAT) ||
        H5Sget_simple_extent_npoints(space.get()) != 1) {
        throw IoError("cannot read " + where.file + ": " + where.path + ": " + what +
                      " is not a number");
    }
    if (H5Aread(attribute.get(), memory_type, value) < 0) {
        fail("read", where, what);
    }
}

void write_attribute(hid_t object, const Location& where, std::string_view name,
                     std::span<const std::int64_t> values) {
    const hsize_t size = values.size();
    DataspaceHandle space(H5Screate_simple(1, &size, nullptr));
    if (!space) {
        fail("write", where, attribute_what(name));
    }
    write_attribute_data(object, where, name, TypeOf<std::int64_t>::file(),
                         TypeOf<std::int64_t>::memory(), space.get(), values.data());
}

} // namespace detail

Location Group::child(std::string_view name) const {
    const std::string& path = where_.path;
    return {where_.file, (path.ends_with('/') ? path : path + "/") + std::string(name)};
}

Group Group::create_group(std::string_view name) const {
    Location at = child(name);
    GroupHandle group(
        H5Gcreate2(id(), std::string(name).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!group) {
        fail("write", at, "create group");
    }
    return Group(std::move(group), std::move(at));
}

Group Group::open_group(std::string_view name) const {
    Location at = child(name);
    GroupHandle group(H5Gopen2(id(), std::string(name).c_str(), H5P_DEFAULT));
    if (!group) {
        fail("read", at, "open group");
    }
    return Group(std::move(group), std::move(at));
}

Dataset Group::write_dataset(std::string_view name, hid_t memory_type, hid_t file_type,
                             std::size_t element_size, const void* data, std::size_t count,
                             const std::vector<hsize_t>& dims, Growth growth) const {
    // A caller's bug, not a user's: but a wrong count would read past `data`.
    const hsize_t total =
        std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
    if (dims.empty() || dims.size() > 3 || total != count) {
        throw std::invalid_argument("hdf5::Group::write_dataset: dims do not match the values");
    }
    Location at = child(name);
    const bool extendible = growth != Growth::none;
    std::vector<hsize_t> max_dims = dims;
    if (extendible) {
        max_dims[0] = H5S_UNLIMITED;
    }
    DataspaceHandle space(
        H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()));
    PropertyListHandle create(H5Pcreate(H5P_DATASET_CREATE));
    if (!space || !create) {
        fail("write", at, "create dataset");
    }
    // A row is everything under one first index: (B, 3) values of a (N, B, 3) dataset.
    const std::size_t row_bytes =
        element_size * std::max<hsize_t>(1, std::accumulate(dims.begin() + 1, dims.end(),
                                                            hsize_t{1}, std::multiplies<>()));
    if (extendible) {
        // Uncompressed chunks take their whole size on disk: smaller ones for those.
        const std::size_t bytes =
            growth == Growth::compressed ? extendible_chunk_bytes : extendible_chunk_bytes / 4;
        std::vector<hsize_t> chunk = dims;
        chunk[0] = std::max<hsize_t>(1, bytes / row_bytes);
        if (H5Pset_chunk(create.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
            (growth == Growth::compressed && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 &&
             (H5Pset_shuffle(create.get()) < 0 || H5Pset_deflate(create.get(), 4) < 0))) {
            fail("write", at, "set chunking and compression");
        }
    } else if (total * element_size >= compress_from_bytes &&
               H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
        std::vector<hsize_t> chunk = dims;
        chunk[0] = std::clamp<hsize_t>(chunk_bytes / row_bytes, 1, dims[0]);
        // Shuffle first: it groups the bytes of doubles by significance, so deflate finds runs.
        if (H5Pset_chunk(create.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
            H5Pset_shuffle(create.get()) < 0 || H5Pset_deflate(create.get(), 4) < 0) {
            fail("write", at, "set chunking and compression");
        }
    }
    DatasetHandle dataset(H5Dcreate2(id(), std::string(name).c_str(), file_type, space.get(),
                                     H5P_DEFAULT, create.get(), H5P_DEFAULT));
    if (!dataset) {
        fail("write", at, "create dataset");
    }
    // Nothing to write for an empty dataset (and HDF5 refuses a null buffer).
    if (total > 0 &&
        H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
        fail("write", at, "write data");
    }
    return Dataset(std::move(dataset), std::move(at));
}

Dataset Group::write_strings(std::string_view name, const std::vector<std::string>& values) const {
    Location at = child(name);
    const DatatypeHandle type = utf8_string_type(at);
    const hsize_t size = values.size();
    DataspaceHandle space(H5Screate_simple(1, &size, nullptr));
    if (!space) {
        fail("write", at, "create dataset");
    }
    DatasetHandle dataset(H5Dcreate2(id(), std::string(name).c_str(), type.get(), space.get(),
                                     H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!dataset) {
        fail("write", at, "create dataset");
    }
    std::vector<const char*> pointers;
    pointers.reserve(values.size());
    for (const std::string& value : values) {
        pointers.push_back(value.c_str());
    }
    if (!values.empty() &&
        H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()) < 0) {
        fail("write", at, "write data");
    }
    return Dataset(std::move(dataset), std::move(at));
}

Dataset Group::write_table(std::string_view name, const CompoundType& type, const void* rows,
                           std::size_t count) const {
    Location at = child(name);
    const hsize_t size = count;
    const hsize_t max_size = H5S_UNLIMITED;
    DataspaceHandle space(H5Screate_simple(1, &size, &max_size));
    PropertyListHandle create(H5Pcreate(H5P_DATASET_CREATE));
    if (!space || !create) {
        fail("write", at, "create table");
    }
    // An extendible dataset must be chunked. A whole chunk is compressed at every write
    // and an append rewrites the last one, so chunks are small (extendible_chunk_bytes).
    const hsize_t chunk = std::max<hsize_t>(
        1, extendible_chunk_bytes / std::max<std::size_t>(1, H5Tget_size(type.file())));
    if (H5Pset_chunk(create.get(), 1, &chunk) < 0) {
        fail("write", at, "set chunking");
    }
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 &&
        (H5Pset_shuffle(create.get()) < 0 || H5Pset_deflate(create.get(), 4) < 0)) {
        fail("write", at, "set compression");
    }
    DatasetHandle dataset(H5Dcreate2(id(), std::string(name).c_str(), type.file(), space.get(),
                                     H5P_DEFAULT, create.get(), H5P_DEFAULT));
    if (!dataset) {
        fail("write", at, "create table");
    }
    if (count > 0 &&
        H5Dwrite(dataset.get(), type.memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, rows) < 0) {
        fail("write", at, "write rows");
    }
    return Dataset(std::move(dataset), std::move(at));
}

bool Group::has(std::string_view name) const {
    const htri_t exists = H5Lexists(id(), std::string(name).c_str(), H5P_DEFAULT);
    if (exists < 0) {
        fail("read", child(name), "look up");
    }
    return exists > 0;
}

void Group::remove(std::string_view name) const {
    if (H5Ldelete(id(), std::string(name).c_str(), H5P_DEFAULT) < 0) {
        fail("write", child(name), "remove");
    }
}

namespace {

// Opens dataset `name` of `group` (found at `where`); IoError naming it when missing.
DatasetHandle open_dataset_in(hid_t group, std::string_view child, const Location& where) {
    const std::string name(child);
    if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        throw IoError("cannot read " + where.file + ": " + where.path + ": no such dataset");
    }
    DatasetHandle dataset(H5Dopen2(group, name.c_str(), H5P_DEFAULT));
    if (!dataset) {
        fail("read", where, "open dataset");
    }
    return dataset;
}

} // namespace

Dataset Group::open_dataset(std::string_view name) const {
    Location at = child(name);
    DatasetHandle dataset = open_dataset_in(id(), name, at);
    return Dataset(std::move(dataset), std::move(at));
}

namespace {

// A transfer property list whose type-conversion buffers fit `bytes`: HDF5's default is
// 1 MiB, allocated and zeroed at every write that converts (every table's): a third of
// a 1,024-deme flush, whose appends are a few rows each.
PropertyListHandle transfer_for(std::size_t bytes, const Location& where) {
    PropertyListHandle transfer(H5Pcreate(H5P_DATASET_XFER));
    if (!transfer ||
        H5Pset_buffer(transfer.get(), std::max<std::size_t>(bytes, 4096), nullptr, nullptr) < 0) {
        fail("write", where, "transfer properties");
    }
    return transfer;
}

// The shape of `dataset`'s dataspace.
std::vector<hsize_t> shape_of(hid_t dataset, const Location& where, std::string_view verb) {
    const DataspaceHandle space(H5Dget_space(dataset));
    const int rank = space ? H5Sget_simple_extent_ndims(space.get()) : -1;
    if (rank < 0) {
        fail(verb, where, "read shape");
    }
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) {
        fail(verb, where, "read shape");
    }
    return dims;
}

} // namespace

void Dataset::append(hid_t memory_type, const void* data, std::size_t count) const {
    std::vector<hsize_t> dims = shape_of(id(), where_, "write");
    const hsize_t row = std::accumulate(dims.begin() + (dims.empty() ? 0 : 1), dims.end(),
                                        hsize_t{1}, std::multiplies<>());
    if (dims.empty() || count % row != 0) {
        throw std::invalid_argument("hdf5::Dataset::append: not whole rows");
    }
    if (count == 0) {
        return;
    }
    std::vector<hsize_t> start(dims.size(), 0);
    start[0] = dims[0];
    std::vector<hsize_t> rows = dims;
    rows[0] = count / row;
    dims[0] += rows[0];
    if (H5Dset_extent(id(), dims.data()) < 0) {
        fail("write", where_, "extend");
    }
    const DataspaceHandle file_space(H5Dget_space(id()));
    const DataspaceHandle memory_space(
        H5Screate_simple(static_cast<int>(rows.size()), rows.data(), nullptr));
    const DatatypeHandle file_type(H5Dget_type(id()));
    const std::size_t element =
        file_type ? std::max(H5Tget_size(file_type.get()), H5Tget_size(memory_type)) : 0;
    const PropertyListHandle transfer = transfer_for(count * element, where_);
    if (!file_space || !memory_space || !file_type ||
        H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, rows.data(),
                            nullptr) < 0 ||
        H5Dwrite(id(), memory_type, memory_space.get(), file_space.get(), transfer.get(), data) <
            0) {
        fail("write", where_, "append");
    }
}

void Dataset::append_rows(const CompoundType& type, const void* rows, std::size_t count) const {
    append(type.memory(), rows, count);
}

void Dataset::write_fields_at(const CompoundType& fields, std::span<const hsize_t> indices,
                              const void* values) const {
    if (indices.empty()) {
        return;
    }
    const hsize_t count = indices.size();
    const DataspaceHandle file_space(H5Dget_space(id()));
    const DataspaceHandle memory_space(H5Screate_simple(1, &count, nullptr));
    // HDF5 converts by field name: the fields `fields` lacks are read back and kept.
    if (!file_space || !memory_space ||
        H5Sselect_elements(file_space.get(), H5S_SELECT_SET, indices.size(), indices.data()) < 0 ||
        H5Dwrite(id(), fields.memory(), memory_space.get(), file_space.get(), H5P_DEFAULT, values) <
            0) {
        fail("write", where_, "write rows");
    }
}

std::vector<hsize_t> Group::dataset_dims(std::string_view name) const {
    const Location at = child(name);
    const DatasetHandle dataset = open_dataset_in(id(), name, at);
    return shape_of(dataset.get(), at, "read");
}

void Group::read_dataset(std::string_view name, hid_t memory_type, void* data,
                         std::size_t count) const {
    const Location at = child(name);
    const DatasetHandle dataset = open_dataset_in(id(), name, at);
    const DatatypeHandle type(H5Dget_type(dataset.get()));
    const H5T_class_t type_class = type ? H5Tget_class(type.get()) : H5T_NO_CLASS;
    if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) {
        throw IoError("cannot read " + at.file + ": " + at.path + ": not a numeric dataset");
    }
    if (count > 0 && H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
        fail("read", at, "read data");
    }
}

std::vector<std::string> Group::read_strings(std::string_view name) const {
    const Location at = child(name);
    const DatasetHandle dataset = open_dataset_in(id(), name, at);
    const DatatypeHandle type(H5Dget_type(dataset.get()));
    const DataspaceHandle space(H5Dget_space(dataset.get()));
    if (!type || !space) {
        fail("read", at, "open dataset");
    }
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) <= 0 ||
        H5Sget_simple_extent_ndims(space.get()) != 1) {
        throw IoError("cannot read " + at.file + ": " + at.path +
                      ": not a 1-D dataset of variable-length strings");
    }
    const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
    // Read in the file's own character set: HDF5 does not convert ASCII to UTF-8.
    std::vector<char*> pointers(count, nullptr);
    if (count > 0 &&
        H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()) < 0) {
        fail("read", at, "read data");
    }
    std::vector<std::string> out;
    out.reserve(count);
    for (char* pointer : pointers) {
        out.emplace_back(pointer != nullptr ? pointer : "");
    }
    if (count > 0) {
        vlen_reclaim(type.get(), space.get(), pointers.data());
    }
    return out;
}

bool Group::table_has_field(std::string_view name, std::string_view field) const {
    const Location at = child(name);
    const DatasetHandle dataset = open_dataset_in(id(), name, at);
    const DatatypeHandle file_type(H5Dget_type(dataset.get()));
    if (!file_type || H5Tget_class(file_type.get()) != H5T_COMPOUND) {
        throw IoError("cannot read " + at.file + ": " + at.path + ": not a table");
    }
    const bool found = H5Tget_member_index(file_type.get(), std::string(field).c_str()) >= 0;
    H5Eclear2(H5E_DEFAULT);
    return found;
}

std::size_t Group::table_rows(std::string_view name, const CompoundType& type) const {
    const Location at = child(name);
    const DatasetHandle dataset = open_dataset_in(id(), name, at);
    const DatatypeHandle file_type(H5Dget_type(dataset.get()));
    if (!file_type || H5Tget_class(file_type.get()) != H5T_COMPOUND) {
        throw IoError("cannot read " + at.file + ": " + at.path + ": not a table");
    }
    for (const std::string& field : type.names()) {
        if (H5Tget_member_index(file_type.get(), field.c_str()) < 0) {
            H5Eclear2(H5E_DEFAULT);
            throw IoError("cannot read " + at.file + ": " + at.path + ": no field '" + field + "'");
        }
    }
    const std::vector<hsize_t> dims = dataset_dims(name);
    if (dims.size() != 1) {
        throw IoError("cannot read " + at.file + ": " + at.path + ": a table is one-dimensional");
    }
    return static_cast<std::size_t>(dims[0]);
}

void Group::read_table_rows(std::string_view name, const CompoundType& type, void* rows,
                            std::size_t count) const {
    const Location at = child(name);
    const DatasetHandle dataset = open_dataset_in(id(), name, at);
    if (count > 0 &&
        H5Dread(dataset.get(), type.memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, rows) < 0) {
        fail("read", at, "read rows");
    }
}

Group::VlenGuard::~VlenGuard() {
    if (!type_.has_strings() || count_ == 0) {
        return;
    }
    const hsize_t size = count_;
    const DataspaceHandle space(H5Screate_simple(1, &size, nullptr));
    // Frees each string HDF5 allocated (null pointers of unread rows are skipped).
    if (space) {
        vlen_reclaim(type_.memory(), space.get(), rows_);
    }
}

namespace {

// Files keep their free space across opens (HDF5's persistent free-space manager): a
// file updated in place reuses what its rewritten chunks and attributes freed, instead
// of growing by them at every update.
PropertyListHandle creation_properties(const std::string& shown_as) {
    PropertyListHandle create(H5Pcreate(H5P_FILE_CREATE));
    if (!create ||
        H5Pset_file_space_strategy(create.get(), H5F_FSPACE_STRATEGY_FSM_AGGR, 1, 1) < 0) {
        fail("create", {shown_as, ""}, "file space strategy");
    }
    return create;
}

} // namespace

File File::create(const std::filesystem::path& path, std::string shown_as, bool keep_free_space) {
    quiet_errors();
    if (shown_as.empty()) {
        shown_as = path.string();
    }
    // Semi-strong close: H5Fclose fails while an object is open, instead of leaving the
    // file open behind our back (a file renamed before it is complete).
    PropertyListHandle access(H5Pcreate(H5P_FILE_ACCESS));
    if (!access || H5Pset_fclose_degree(access.get(), H5F_CLOSE_SEMI) < 0) {
        fail("create", {shown_as, ""}, "");
    }
    PropertyListHandle create;
    if (keep_free_space) {
        create = creation_properties(shown_as);
    }
    FileHandle file(
        H5Fcreate(path.c_str(), H5F_ACC_TRUNC, create ? create.get() : H5P_DEFAULT, access.get()));
    if (!file) {
        fail("create", {shown_as, ""}, "");
    }
    return File(std::move(file), std::move(shown_as));
}

File File::create_in_memory(std::string shown_as) {
    quiet_errors();
    // Files open in HDF5 need distinct names, even in memory.
    static std::atomic<unsigned long> serial{0};
    std::string name = "strider-in-memory-";
    name += std::to_string(serial++);
    PropertyListHandle access(H5Pcreate(H5P_FILE_ACCESS));
    if (!access || H5Pset_fclose_degree(access.get(), H5F_CLOSE_SEMI) < 0 ||
        H5Pset_fapl_core(access.get(), std::size_t{1} << 20, false) < 0) {
        fail("create", {shown_as, ""}, "in memory");
    }
    FileHandle file(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()));
    if (!file) {
        fail("create", {shown_as, ""}, "in memory");
    }
    return File(std::move(file), std::move(shown_as));
}

std::string File::image() const {
    if (H5Fflush(handle_.get(), H5F_SCOPE_LOCAL) < 0) {
        fail("write", {name_, ""}, "flush");
    }
    const ssize_t size = H5Fget_file_image(handle_.get(), nullptr, 0);
    if (size < 0) {
        fail("write", {name_, ""}, "file image");
    }
    std::string bytes(static_cast<std::size_t>(size), '\0');
    if (H5Fget_file_image(handle_.get(), bytes.data(), bytes.size()) != size) {
        fail("write", {name_, ""}, "file image");
    }
    return bytes;
}

File File::open(const std::filesystem::path& path) {
    quiet_errors();
    FileHandle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!file) {
        fail("open", {path.string(), ""}, "");
    }
    return File(std::move(file), path.string());
}

File File::open_for_update(const std::filesystem::path& path, std::string shown_as) {
    quiet_errors();
    PropertyListHandle access(H5Pcreate(H5P_FILE_ACCESS));
    if (!access || H5Pset_fclose_degree(access.get(), H5F_CLOSE_SEMI) < 0) {
        fail("write", {shown_as, ""}, "");
    }
    FileHandle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, access.get()));
    if (!file) {
        fail("write", {shown_as, ""}, "open");
    }
    return File(std::move(file), std::move(shown_as));
}

Group File::root() const {
    GroupHandle group(H5Gopen2(handle_.get(), "/", H5P_DEFAULT));
    if (!group) {
        fail("read", {name_, "/"}, "open group");
    }
    return Group(std::move(group), {name_, "/"});
}

void File::close() {
    if (!handle_) {
        return;
    }
    // Never twice: after a failed H5Fclose (a flush that hit a full disk), HDF5 1.10 has
    // freed the file but keeps its id, and closing that id again reads freed memory.
    if (H5Fclose(handle_.release()) < 0) {
        fail("write", {name_, ""}, "close");
    }
}

} // namespace strider::io::hdf5
