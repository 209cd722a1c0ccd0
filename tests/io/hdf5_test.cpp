// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of the HDF5 layer: what it writes reads back equal through the plain C API.

#include "io/hdf5.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace strider::io::hdf5 {
namespace {

namespace fs = std::filesystem;

// Reading back with the C API only, so the test does not trust the layer it checks.
struct Reader {
    explicit Reader(const fs::path& path)
        : file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
    ~Reader() { H5Fclose(file); }
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;

    std::string string_attribute(const char* object, const char* name) const {
        const hid_t attribute = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t type = H5Aget_type(attribute);
        EXPECT_TRUE(H5Tis_variable_str(type) > 0);
        EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8);
        char* text = nullptr;
        EXPECT_GE(H5Aread(attribute, type, &text), 0);
        std::string out = text != nullptr ? text : "(null)";
        H5free_memory(text);
        H5Tclose(type);
        H5Aclose(attribute);
        return out;
    }

    template <class T>
    std::vector<T> attribute(const char* object, const char* name, hid_t memory_type) const {
        const hid_t attribute = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t space = H5Aget_space(attribute);
        std::vector<T> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        EXPECT_GE(H5Aread(attribute, memory_type, out.data()), 0);
        H5Sclose(space);
        H5Aclose(attribute);
        return out;
    }

    std::vector<hsize_t> dims(const char* path) const {
        const hid_t dataset = H5Dopen2(file, path, H5P_DEFAULT);
        const hid_t space = H5Dget_space(dataset);
        std::vector<hsize_t> out(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
        H5Sget_simple_extent_dims(space, out.data(), nullptr);
        H5Sclose(space);
        H5Dclose(dataset);
        return out;
    }

    template <class T>
    std::vector<T> values(const char* path, hid_t memory_type) const {
        const hid_t dataset = H5Dopen2(file, path, H5P_DEFAULT);
        const hid_t space = H5Dget_space(dataset);
        std::vector<T> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        if (!out.empty()) {
            EXPECT_GE(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0);
        }
        H5Sclose(space);
        H5Dclose(dataset);
        return out;
    }

    // The chunk shape of a chunked dataset.
    std::vector<hsize_t> chunk(const char* path) const {
        const hid_t dataset = H5Dopen2(file, path, H5P_DEFAULT);
        const hid_t create = H5Dget_create_plist(dataset);
        std::vector<hsize_t> out(8);
        out.resize(static_cast<std::size_t>(H5Pget_chunk(create, 8, out.data())));
        H5Pclose(create);
        H5Dclose(dataset);
        return out;
    }

    // Layout and number of filters of a dataset.
    std::pair<H5D_layout_t, int> storage(const char* path) const {
        const hid_t dataset = H5Dopen2(file, path, H5P_DEFAULT);
        const hid_t create = H5Dget_create_plist(dataset);
        const std::pair<H5D_layout_t, int> out = {H5Pget_layout(create), H5Pget_nfilters(create)};
        H5Pclose(create);
        H5Dclose(dataset);
        return out;
    }

    hid_t file;
};

class Hdf5Test : public ::testing::Test {
protected:
    testing::TempDir dir_{"strider_hdf5_test"};
    fs::path path_ = dir_.path() / "test.h5";
};

TEST_F(Hdf5Test, AttributesReadBackEqual) {
    {
        File file = File::create(path_);
        const Group root = file.root();
        root.write_attribute("text", "κ = 0.12");
        root.write_attribute("number", 0.1);
        root.write_attribute("count", std::int64_t{-42});
        const std::array<std::int64_t, 2> version = {1, 1};
        root.create_group("h5md").write_attribute("version", version);
    }
    const Reader read(path_);
    EXPECT_EQ(read.string_attribute("/", "text"), "κ = 0.12");
    EXPECT_EQ(read.attribute<double>("/", "number", H5T_NATIVE_DOUBLE), std::vector<double>{0.1});
    EXPECT_EQ(read.attribute<std::int64_t>("/", "count", H5T_NATIVE_INT64),
              std::vector<std::int64_t>{-42});
    EXPECT_EQ(read.attribute<std::int64_t>("/h5md", "version", H5T_NATIVE_INT64),
              (std::vector<std::int64_t>{1, 1}));
}

TEST_F(Hdf5Test, LongStringAttributeIsStoredWhole) {
    // Beyond the 64 KiB an attribute may hold in place: variable-length strings live outside.
    const std::string text(200000, 'x');
    {
        File file = File::create(path_);
        file.root().write_attribute("config", text);
    }
    EXPECT_EQ(Reader(path_).string_attribute("/", "config"), text);
}

TEST_F(Hdf5Test, DatasetsReadBackEqual) {
    const std::vector<double> row = {0.5, -1.25, 3.0};
    const std::vector<double> matrix = {1, 2, 3, 4, 5, 6};
    const std::vector<std::int64_t> steps = {1, 2, 3, 1LL << 40};
    const std::vector<std::uint8_t> flags = {0, 1, 1, 0};
    const std::vector<std::string> names = {"hip_left_x", "knee_left", "ü"};
    {
        File file = File::create(path_);
        const Group group = file.root().create_group("g");
        group.write_dataset<double>("row", row, {3}).write_attribute("unit", "m");
        group.write_dataset<double>("matrix", matrix, {2, 3});
        group.write_dataset<std::int64_t>("steps", steps, {4});
        group.write_dataset<std::uint8_t>("flags", flags, {2, 2});
        group.write_dataset<double>("empty", std::vector<double>{}, {0, 3});
        group.write_strings("names", names);
    }
    const Reader read(path_);
    EXPECT_EQ(read.values<double>("/g/row", H5T_NATIVE_DOUBLE), row);
    EXPECT_EQ(read.string_attribute("/g/row", "unit"), "m");
    EXPECT_EQ(read.dims("/g/matrix"), (std::vector<hsize_t>{2, 3}));
    EXPECT_EQ(read.values<double>("/g/matrix", H5T_NATIVE_DOUBLE), matrix);
    EXPECT_EQ(read.values<std::int64_t>("/g/steps", H5T_NATIVE_INT64), steps);
    EXPECT_EQ(read.dims("/g/flags"), (std::vector<hsize_t>{2, 2}));
    EXPECT_EQ(read.values<std::uint8_t>("/g/flags", H5T_NATIVE_UINT8), flags);
    EXPECT_EQ(read.dims("/g/empty"), (std::vector<hsize_t>{0, 3}));
    EXPECT_EQ(read.storage("/g/row"), std::make_pair(H5D_CONTIGUOUS, 0));

    const hid_t dataset = H5Dopen2(read.file, "/g/names", H5P_DEFAULT);
    const hid_t type = H5Dget_type(dataset);
    EXPECT_TRUE(H5Tis_variable_str(type) > 0);
    std::vector<char*> texts(names.size());
    ASSERT_GE(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data()), 0);
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(std::string(texts[i]), names[i]);
        H5free_memory(texts[i]);
    }
    H5Tclose(type);
    H5Dclose(dataset);
}

TEST_F(Hdf5Test, LargeDatasetIsChunkedCompressedAndExact) {
    std::vector<double> values(4000 * 26);
    for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = 0.001 * static_cast<double>(i % 977) - 0.3;
    }
    {
        File file = File::create(path_);
        file.root().write_dataset<double>("angles", values, {4000, 26});
    }
    const Reader read(path_);
    EXPECT_EQ(read.storage("/angles"), std::make_pair(H5D_CHUNKED, 2)); // shuffle, deflate
    EXPECT_EQ(read.values<double>("/angles", H5T_NATIVE_DOUBLE), values);
}

TEST_F(Hdf5Test, ThreeDimensionalDatasetIsChunkedAlongItsFirstDimension) {
    // (samples, bodies, xyz), as a trajectory's body positions: 1000 × 15 × 3 doubles.
    std::vector<double> values(1000 * 15 * 3);
    for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = 0.25 * static_cast<double>(i % 613);
    }
    {
        File file = File::create(path_);
        file.root().write_dataset<double>("positions", values, {1000, 15, 3});
        file.root().write_dataset<double>("small", std::span(values).first(6), {1, 2, 3});
        EXPECT_THROW(file.root().write_dataset<double>("wrong", values, {1000, 15, 2}),
                     std::invalid_argument);
    }
    const Reader read(path_);
    EXPECT_EQ(read.dims("/positions"), (std::vector<hsize_t>{1000, 15, 3}));
    EXPECT_EQ(read.storage("/positions"), std::make_pair(H5D_CHUNKED, 2));
    // 256 KiB chunks of whole rows: 256 KiB / (15 · 3 · 8 bytes) = 728 samples.
    EXPECT_EQ(read.chunk("/positions"), (std::vector<hsize_t>{728, 15, 3}));
    EXPECT_EQ(read.values<double>("/positions", H5T_NATIVE_DOUBLE), values);
    EXPECT_EQ(read.dims("/small"), (std::vector<hsize_t>{1, 2, 3}));
    EXPECT_EQ(read.storage("/small"), std::make_pair(H5D_CONTIGUOUS, 0));
}

TEST_F(Hdf5Test, MissingFileGivesIoErrorNamingIt) {
    const fs::path missing = dir_.path() / "no" / "such.h5";
    try {
        File::open(missing);
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot open " + missing.string() + ": " + std::strerror(ENOENT));
    }
    EXPECT_THROW(File::create(missing), IoError);
}

TEST_F(Hdf5Test, ErrorNamesTheObject) {
    File file = File::create(path_);
    const Group group = file.root().create_group("observables");
    try {
        group.create_group("observables").create_group("pelvis");
        group.create_group("observables");
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + path_.string() +
                                             ": /observables/observables: create group: name "
                                             "already exists");
    }
    try {
        group.write_attribute("", 1.0); // HDF5 has no attribute without a name
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(": /observables: attribute '': "), std::string::npos)
            << e.what();
    }
}

TEST_F(Hdf5Test, WritingAnAttributeAgainReplacesIt) {
    File file = File::create(path_);
    const Group root = file.root();
    root.write_attribute("status", "running");
    root.write_attribute("count", std::int64_t{1});
    root.write_attribute("status", "complete");
    root.write_attribute("count", 2.5); // of another type, too
    EXPECT_EQ(root.read_string_attribute("status"), "complete");
    EXPECT_EQ(root.read_attribute<double>("count"), 2.5);
}

TEST_F(Hdf5Test, CloseRefusesWhileAnObjectIsOpen) {
    File file = File::create(path_);
    {
        const Group open = file.root().create_group("g");
        EXPECT_THROW(file.close(), IoError);
    }
    EXPECT_NO_THROW(file.close());
    EXPECT_GT(H5Fis_hdf5(path_.c_str()), 0);
}

TEST_F(Hdf5Test, HandleClosesOnceAndMoves) {
    const hid_t id = H5Screate(H5S_SCALAR);
    {
        DataspaceHandle a(id);
        DataspaceHandle b(std::move(a));
        EXPECT_FALSE(a); // NOLINT(bugprone-use-after-move): moved-from is empty by contract
        EXPECT_EQ(b.get(), id);
        DataspaceHandle c;
        c = std::move(b);
        EXPECT_EQ(c.get(), id);
        EXPECT_GT(H5Iis_valid(id), 0);
    }
    EXPECT_LE(H5Iis_valid(id), 0);
}

TEST_F(Hdf5Test, AttributesOfEveryKindReadBack) {
    File file = File::create(path_);
    const Group root = file.root();
    root.write_attribute("text", "κ = 0.12");
    root.write_attribute("names", std::vector<std::string>{"node-a", "", "node-c"});
    root.write_attribute("none", std::vector<std::string>{});
    root.write_attribute("count", std::int64_t{-42});
    root.write_attribute("seed", std::uint64_t{18446744073709551615ULL});
    root.write_attribute("number", 0.1);
    EXPECT_TRUE(root.has_attribute("text"));
    EXPECT_FALSE(root.has_attribute("missing"));
    EXPECT_EQ(root.read_string_attribute("text"), "κ = 0.12");
    EXPECT_EQ(root.read_strings_attribute("names"),
              (std::vector<std::string>{"node-a", "", "node-c"}));
    EXPECT_TRUE(root.read_strings_attribute("none").empty());
    EXPECT_EQ(root.read_attribute<std::int64_t>("count"), -42);
    EXPECT_EQ(root.read_attribute<std::uint64_t>("seed"), 18446744073709551615ULL);
    EXPECT_EQ(root.read_attribute<double>("number"), 0.1);
    EXPECT_EQ(root.read_attribute<double>("count"), -42.0); // HDF5 converts numbers
}

TEST_F(Hdf5Test, ReadingAMissingOrWrongAttributeNamesIt) {
    File file = File::create(path_);
    const Group group = file.root().create_group("g");
    group.write_attribute("number", 1.5);
    group.write_attribute("text", "x");
    const auto message = [](const std::function<void()>& read) {
        try {
            read();
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(message([&] { group.read_string_attribute("missing"); }),
              "cannot read " + path_.string() + ": /g: no attribute 'missing'");
    EXPECT_EQ(message([&] { group.read_string_attribute("number"); }),
              "cannot read " + path_.string() + ": /g: attribute 'number' is not a string");
    EXPECT_EQ(message([&] { group.read_attribute<double>("text"); }),
              "cannot read " + path_.string() + ": /g: attribute 'text' is not a number");
}

TEST_F(Hdf5Test, FixedSizeStringAttributeReads) {
    {
        File file = File::create(path_);
        // As other tools write strings: fixed size, NUL padded.
        const hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, 16);
        H5Tset_strpad(type, H5T_STR_NULLPAD);
        const hid_t space = H5Screate(H5S_SCALAR);
        const hid_t attribute =
            H5Acreate2(file.root().id(), "format", type, space, H5P_DEFAULT, H5P_DEFAULT);
        char text[16] = "strider-run";
        H5Awrite(attribute, type, text);
        H5Aclose(attribute);
        H5Sclose(space);
        H5Tclose(type);
    }
    File file = File::open(path_);
    EXPECT_EQ(file.root().read_string_attribute("format"), "strider-run");
}

struct Row {
    std::int64_t step;
    double value;
    std::uint8_t flag;
    std::uint64_t hash;
    const char* name;
};

CompoundType row_type() {
    CompoundType type(sizeof(Row));
    type.field<std::int64_t>("step", offsetof(Row, step))
        .field<double>("value", offsetof(Row, value))
        .field<std::uint8_t>("flag", offsetof(Row, flag))
        .field<std::uint64_t>("hash", offsetof(Row, hash))
        .string_field("name", offsetof(Row, name));
    return type;
}

TEST_F(Hdf5Test, TableIsChunkedExtendibleCompressedAndReadsBackEqual) {
    const std::vector<Row> rows = {{1, 0.5, 1, 18446744073709551615ULL, "first"},
                                   {2, -1e300, 0, 7, ""},
                                   {3, 0.1, 255, 0, "κ"}};
    {
        File file = File::create(path_);
        file.root().write_table("table", row_type(), rows.data(), rows.size());
        file.root().write_table("empty", row_type(), nullptr, 0);
    }
    const Reader read(path_);
    EXPECT_EQ(read.storage("/table"), std::make_pair(H5D_CHUNKED, 2));
    const hid_t dataset = H5Dopen2(read.file, "/table", H5P_DEFAULT);
    const hid_t space = H5Dget_space(dataset);
    hsize_t size = 0;
    hsize_t max_size = 0;
    H5Sget_simple_extent_dims(space, &size, &max_size);
    EXPECT_EQ(size, 3u);
    EXPECT_EQ(max_size, H5S_UNLIMITED);
    const hid_t type = H5Dget_type(dataset);
    EXPECT_EQ(H5Tget_nmembers(type), 5);
    EXPECT_EQ(H5Tget_size(type), 8u + 8u + 1u + 8u + sizeof(char*)); // packed
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(dataset);

    File file = File::open(path_);
    std::vector<std::string> names;
    std::vector<std::int64_t> steps;
    file.root().read_table<Row>("table", row_type(), [&](const Row& row) {
        steps.push_back(row.step);
        names.emplace_back(row.name != nullptr ? row.name : "(null)");
        EXPECT_EQ(row.value, rows[steps.size() - 1].value);
        EXPECT_EQ(row.flag, rows[steps.size() - 1].flag);
        EXPECT_EQ(row.hash, rows[steps.size() - 1].hash);
    });
    EXPECT_EQ(steps, (std::vector<std::int64_t>{1, 2, 3}));
    EXPECT_EQ(names, (std::vector<std::string>{"first", "", "κ"}));
    int empty_rows = 0;
    file.root().read_table<Row>("empty", row_type(), [&](const Row&) { ++empty_rows; });
    EXPECT_EQ(empty_rows, 0);
}

TEST_F(Hdf5Test, ReadingATableWithoutAFieldNamesIt) {
    struct Small {
        std::int64_t step;
    };
    {
        File file = File::create(path_);
        CompoundType small(sizeof(Small));
        small.field<std::int64_t>("step", offsetof(Small, step));
        const Small rows[] = {{4}};
        file.root().write_table("table", small, rows, 1);
    }
    File file = File::open(path_);
    try {
        file.root().read_table<Row>("table", row_type(), [](const Row&) {});
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot read " + path_.string() + ": /table: no field 'value'");
    }
    try {
        file.root().read_table<Row>("missing", row_type(), [](const Row&) {});
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot read " + path_.string() + ": /missing: no such dataset");
    }
}

TEST_F(Hdf5Test, DatasetsReadBackWithTheirShape) {
    const std::vector<std::uint8_t> bytes = {55, 51, 3, 42, 3, 7, 6, 27};
    {
        File file = File::create(path_);
        file.root().write_dataset<std::uint8_t>("program", bytes, {2, 4});
        file.root().write_dataset<double>("none", std::vector<double>{}, {0});
    }
    File file = File::open(path_);
    std::vector<hsize_t> dims;
    EXPECT_EQ(file.root().read_dataset<std::uint8_t>("program", dims), bytes);
    EXPECT_EQ(dims, (std::vector<hsize_t>{2, 4}));
    EXPECT_TRUE(file.root().read_dataset<double>("none", dims).empty());
    EXPECT_EQ(dims, (std::vector<hsize_t>{0}));
    EXPECT_TRUE(file.root().has("program"));
    EXPECT_FALSE(file.root().has("champion"));
}

TEST_F(Hdf5Test, IsHdf5TellsHdf5FromOtherFiles) {
    File::create(path_).close();
    EXPECT_TRUE(is_hdf5(path_));
    const fs::path text = dir_.path() / "text.h5";
    std::ofstream(text) << "not HDF5";
    EXPECT_FALSE(is_hdf5(text));
    EXPECT_FALSE(is_hdf5(dir_.path() / "missing.h5"));
    EXPECT_FALSE(is_hdf5(dir_.path()));
}

} // namespace
} // namespace strider::io::hdf5
