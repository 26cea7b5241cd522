// Checkpoint integrity (particles/checkpoint_file.hpp): a checkpoint with any bit flipped, cut
// short at any length, empty or replaced by garbage is refused as bad input naming the file
// (InputError; `freecool particles --resume` exits 2), never resumed from.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "particles/run.hpp"

namespace freecool::particles {
namespace {

namespace fs = std::filesystem;

const std::string case_text =
    "[system]\ndimension = 2\nparticles = 200\npacking_fraction = 0.05\nrestitution = 0.9\n"
    "[preparation]\nequilibration_collisions = 2\n[run]\nstop_tau = 0.2\n"
    "[output]\nsamples_per_decade = 5\n";

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_all(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

class CheckpointIntegrity : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("freecool_checkpoint_integrity_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    RunOptions options;
    options.progress = false;
    options.handle_signals = false;
    ASSERT_TRUE(run_particles(parse_case(case_text, "test"), dir_, options).completed);
    original_ = read_all(checkpoint());
    ASSERT_GT(original_.size(), 1000u);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path checkpoint() const { return dir_ / "particles.checkpoint"; }
  // Resumes with a later stop_tau; returns the InputError's message ("" if it resumed).
  std::string resume_message(const std::string& bytes) {
    write_all(checkpoint(), bytes);
    RunOptions options;
    options.progress = false;
    options.handle_signals = false;
    options.resume = true;
    try {
      run_particles(parse_case(case_text, "test", {"run.stop_tau=0.4"}), dir_, options);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  }
  fs::path dir_;
  std::string original_;
};

TEST_F(CheckpointIntegrity, EveryFlippedBitIsRefusedAsCorrupt) {
  std::mt19937_64 random(7);
  std::vector<std::size_t> bits;
  for (std::size_t byte = 0; byte < 64; ++byte) bits.push_back(8 * byte + byte % 8);  // header
  for (int k = 0; k < 200; ++k) bits.push_back(random() % (8 * original_.size()));
  for (const std::size_t bit : bits) {
    std::string bytes = original_;
    bytes[bit / 8] = char(bytes[bit / 8] ^ (1 << (bit % 8)));
    const std::string message = resume_message(bytes);
    EXPECT_NE(message.find(checkpoint().string()), std::string::npos) << "bit " << bit << ": " << message;
  }
  // The payload's bits give the checksum message.
  std::string bytes = original_;
  bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x10);
  EXPECT_NE(resume_message(bytes).find("corrupt checkpoint " + checkpoint().string() + " (checksum"),
            std::string::npos);
}

TEST_F(CheckpointIntegrity, TruncatedEmptyAndGarbageCheckpointsAreRefused) {
  for (const std::size_t length : {std::size_t(0), std::size_t(1), std::size_t(20),
                                   std::size_t(40), std::size_t(45), original_.size() / 3,
                                   original_.size() - 1}) {
    const std::string message = resume_message(original_.substr(0, length));
    EXPECT_NE(message.find(checkpoint().string()), std::string::npos) << length << ": " << message;
  }
  std::string garbage(original_.size(), '\0');
  std::mt19937_64 random(3);
  for (char& c : garbage) c = char(random());
  EXPECT_NE(resume_message(garbage).find(checkpoint().string()), std::string::npos);
  EXPECT_NE(resume_message(original_ + "x").find("corrupt checkpoint"), std::string::npos);
  EXPECT_EQ(resume_message(original_), "");  // the intact checkpoint resumes
}

TEST_F(CheckpointIntegrity, ACheckpointOfAnotherFormatVersionIsRefusedNamingBoth) {
  // The same sealed payload under the format line of an older version.
  const std::string current = "freecool particles checkpoint v5\n";
  ASSERT_EQ(original_.substr(0, current.size()), current);
  std::string older = original_;
  older[current.size() - 2] = '4';
  const std::string message = resume_message(older);
  EXPECT_NE(message.find("'freecool particles checkpoint v4'"), std::string::npos) << message;
  EXPECT_NE(message.find("reads 'freecool particles checkpoint v5' only"), std::string::npos)
      << message;
  EXPECT_NE(message.find(checkpoint().string()), std::string::npos) << message;
}

TEST_F(CheckpointIntegrity, TheCommandExitsWith2OnAFlippedBit) {
  std::string bytes = original_;
  bytes[bytes.size() / 3] = char(bytes[bytes.size() / 3] ^ 0x01);
  write_all(checkpoint(), bytes);
  const fs::path case_file = dir_ / "case.toml";
  std::ofstream(case_file) << case_text;
  const std::string command = std::string(FREECOOL_EXECUTABLE) + " particles " +
                              case_file.string() + " --quiet --resume --set run.stop_tau=0.4 --out " +
                              dir_.string() + " > /dev/null 2> " + (dir_ / "err").string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(read_all(dir_ / "err").find("corrupt checkpoint"), std::string::npos);
}

}  // namespace
}  // namespace freecool::particles
