// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The RAII layer over HDF5: files, groups, attributes and datasets, each failure an IoError.

#include "io/hdf5.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace strider::io::hdf5 {
namespace {

// Datasets smaller than this are contiguous: compressing them saves nothing.
constexpr std::size_t compress_from_bytes = 16 * 1024;
// Chunks of about this size keep deflate effective and fit HDF5's 1 MiB chunk cache.
constexpr std::size_t chunk_bytes = 256 * 1024;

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
    AttributeHandle attribute(
        H5Acreate2(object, std::string(name).c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT));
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

} // namespace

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
                             const std::vector<hsize_t>& dims) const {
    // A caller's bug, not a user's: but a wrong count would read past `data`.
    const hsize_t total =
        std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
    if (dims.empty() || dims.size() > 2 || total != count) {
        throw std::invalid_argument("hdf5::Group::write_dataset: dims do not match the values");
    }
    Location at = child(name);
    DataspaceHandle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
    PropertyListHandle create(H5Pcreate(H5P_DATASET_CREATE));
    if (!space || !create) {
        fail("write", at, "create dataset");
    }
    const std::size_t row_bytes = element_size * (dims.size() == 2 ? dims[1] : 1);
    if (total * element_size >= compress_from_bytes && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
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

File File::create(const std::filesystem::path& path, std::string shown_as) {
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
    FileHandle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()));
    if (!file) {
        fail("create", {shown_as, ""}, "");
    }
    return File(std::move(file), std::move(shown_as));
}

File File::open(const std::filesystem::path& path) {
    quiet_errors();
    FileHandle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!file) {
        fail("open", {path.string(), ""}, "");
    }
    return File(std::move(file), path.string());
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
    // On failure the file stays open (an object in it is): the handle keeps it, to retry.
    if (H5Fclose(handle_.get()) < 0) {
        fail("write", {name_, ""}, "close");
    }
    handle_.release();
}

} // namespace strider::io::hdf5
