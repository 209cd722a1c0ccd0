// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// RunLock: one writer per run file, released by the kernel when its process dies.

#include "io/io_error.hpp"
#include "io/run_lock.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace strider::io {
namespace {

std::string message_of_second_lock(const std::filesystem::path& run) {
    try {
        RunLock::acquire(run);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

TEST(RunLock, a_second_writer_is_refused_with_the_holder_named) {
    testing::TempDir dir("run_lock");
    const auto run = dir.path() / "run.h5";
    std::optional<RunLock> first = RunLock::acquire(run);
    EXPECT_TRUE(first->held());
    std::ifstream note(RunLock::path_for(run));
    std::stringstream text;
    text << note.rdbuf();
    EXPECT_EQ(text.str().rfind("pid " + std::to_string(getpid()) + " on ", 0), 0u) << text.str();

    const std::string message = message_of_second_lock(run);
    EXPECT_NE(message.find(run.string() + " is in use by another strider process (pid " +
                           std::to_string(getpid())),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";

    first.reset();
    EXPECT_TRUE(RunLock::acquire(run).held()) << "free again once its holder let go";
}

TEST(RunLock, a_killed_holder_leaves_the_run_free) {
    testing::TempDir dir("run_lock");
    const auto run = dir.path() / "run.h5";
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const RunLock lock = RunLock::acquire(run);
        const char ok = lock.held() ? 'y' : 'n';
        [[maybe_unused]] const auto n = write(ready[1], &ok, 1);
        pause();
        _exit(0);
    }
    char ok = 0;
    ASSERT_EQ(read(ready[0], &ok, 1), 1);
    EXPECT_EQ(ok, 'y');
    const std::string message = message_of_second_lock(run);
    EXPECT_NE(message.find("(pid " + std::to_string(child) + " on "), std::string::npos) << message;
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    EXPECT_TRUE(RunLock::acquire(run).held()) << "kill -9 releases the lock";
    close(ready[0]);
    close(ready[1]);
}

TEST(RunLock, an_unwritable_folder_holds_nothing_and_leaves_the_error_to_the_run_file) {
    testing::TempDir dir("run_lock");
    const RunLock lock = RunLock::acquire(dir.path() / "missing" / "run.h5");
    EXPECT_FALSE(lock.held());
}

} // namespace
} // namespace strider::io
