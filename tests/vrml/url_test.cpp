// resolveUrl against a table of urls: a url with a scheme other than file: is remote and resolves to nothing,
// even when a file of the same name lies beside the model (fdpedit never fetches, and never substitutes);
// file: urls, plain paths and Windows drive letters resolve on the local disk.
#include "vrml/url.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <string>

namespace fdp::vrml {
namespace {

namespace fs = std::filesystem;

struct UrlCase {
    const char* url;
    bool remote;
    const char* scheme;  // as reported, lower case
    const char* path;    // relative to the model folder; "" when nothing resolves
};

class ResolveUrl : public ::testing::TestWithParam<UrlCase> {
protected:
    static void SetUpTestSuite()
    {
        folder = fs::temp_directory_path() / ("fdp-url-test-" + std::to_string(::getpid()));
        fs::create_directories(folder / "maps");
        for (const char* name : {"skin.png", "head.wrl", "maps/eye.png"})
            std::ofstream(folder / name) << "x";
    }
    static void TearDownTestSuite() { fs::remove_all(folder); }
    static fs::path folder;
};
fs::path ResolveUrl::folder;

TEST_P(ResolveUrl, ResolvesLocallyOrNotAtAll)
{
    const UrlCase& c = GetParam();
    const ResolvedUrl r = resolveUrl(c.url, (folder / "face.wrl").string());
    EXPECT_EQ(r.remote, c.remote) << c.url;
    EXPECT_EQ(r.scheme, c.scheme) << c.url;
    const std::string expected = *c.path ? (folder / c.path).lexically_normal().string() : std::string();
    EXPECT_EQ(r.path, expected) << c.url;
}

INSTANTIATE_TEST_SUITE_P(
    Table, ResolveUrl,
    ::testing::Values(
        // Remote: reported, never resolved, not even to the file of the same name beside the model.
        UrlCase{"http://example.com/skin.png", true, "http", ""},
        UrlCase{"HTTPS://example.com/skin.png", true, "https", ""},
        UrlCase{"  ftp://example.com/head.wrl", true, "ftp", ""},
        UrlCase{"urn:web3d:media:textures/skin.png", true, "urn", ""},
        UrlCase{"data:image/png;base64,iVBORw0KGgo=", true, "data", ""},
        UrlCase{"javascript:alert(1)", true, "javascript", ""}, UrlCase{"smb://server/share/skin.png", true, "smb", ""},
        UrlCase{"x-custom+v1.2://skin.png", true, "x-custom+v1.2", ""},
        // Local.
        UrlCase{"skin.png", false, "", "skin.png"}, UrlCase{"maps/eye.png", false, "", "maps/eye.png"},
        UrlCase{"maps%2Feye.png", false, "", "maps/eye.png"}, UrlCase{"maps\\eye.png", false, "", "maps/eye.png"},
        UrlCase{"file:skin.png", false, "file", "skin.png"},
        UrlCase{"FILE:maps/eye.png", false, "file", "maps/eye.png"}, UrlCase{"head.wrl#Camera", false, "", "head.wrl"},
        // An exporter's absolute path from another machine falls back to the name beside the model.
        UrlCase{"C:\\Users\\artist\\maps\\skin.png", false, "", "skin.png"},
        UrlCase{"file:///C:/maps/skin.png", false, "file", "skin.png"},
        UrlCase{"/nonexistent-fdpedit/head.wrl", false, "", "head.wrl"},
        // Nothing there.
        UrlCase{"missing.png", false, "", ""}, UrlCase{"", false, "", ""}));

TEST(ResolveUrlFile, AnAbsoluteLocalFileResolvesAsItIs)
{
    const fs::path file = fs::temp_directory_path() / ("fdp-url-abs-" + std::to_string(::getpid()) + ".png");
    std::ofstream(file) << "x";
    const ResolvedUrl plain = resolveUrl(file.string(), "/nonexistent-fdpedit/face.wrl");
    const ResolvedUrl url = resolveUrl("file://" + file.string(), "/nonexistent-fdpedit/face.wrl");
    fs::remove(file);
    EXPECT_FALSE(plain.remote);
    EXPECT_EQ(plain.path, file.string());
    EXPECT_EQ(url.path, file.string());
}

}  // namespace
}  // namespace fdp::vrml
