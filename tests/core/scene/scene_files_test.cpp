// load_scene on files: the name from the stem, empty files, errors that name the file, and
// missing files and folders (core/scene/scene_parser.cpp).
#include "core/io/atomic_file.hpp"
#include "core/scene/scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace fixdec {
namespace {

class SceneFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("fixdec_scene_parser_test_" + std::to_string(::getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override
    {
        std::error_code ec;
        std::filesystem::remove_all(m_dir, ec);
    }
    std::filesystem::path m_dir;
};

TEST_F(SceneFiles, LoadsFileAndNamesItAfterTheStem)
{
    const auto path = m_dir / "drape-3.toml";
    write_file_atomic(path, "[cloth]\nnx = 6\n");
    const Scene s = load_scene(path.string());
    EXPECT_EQ(s.name, "drape-3");
    EXPECT_EQ(s.source_path, path.string());
    EXPECT_EQ(s.cloth.nx, 6);
}

TEST_F(SceneFiles, EmptyFileIsTheDefaultScene)
{
    const auto path = m_dir / "empty.toml";
    write_file_atomic(path, "");
    const Scene s = load_scene(path.string());
    const Scene d;
    EXPECT_EQ(s.name, "empty");
    EXPECT_EQ(s.cloth.nx, d.cloth.nx);
    EXPECT_TRUE(s.effects.empty());
}

TEST_F(SceneFiles, ErrorsNameTheFile)
{
    const auto path = m_dir / "bad.toml";
    write_file_atomic(path, "# comment\n[cloth]\nnx = -3\n");
    try {
        load_scene(path.string());
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path.string() + ":3:6: key 'cloth.nx': expected an integer >= 2, got -3");
    }
}

TEST_F(SceneFiles, MissingFileAndDirectory)
{
    const std::string missing = (m_dir / "nope.toml").string();
    try {
        load_scene(missing);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), missing + ":0:0: cannot open file: No such file or directory");
    }
    try {
        load_scene(m_dir.string());
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(m_dir.string() + ":0:0: cannot read file", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace fixdec
