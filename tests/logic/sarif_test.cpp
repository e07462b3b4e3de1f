// SARIF locations are URI references a code-scanning tool resolves: absolute paths as file://
// URIs, relative ones under %SRCROOT%, characters outside the unreserved set percent-encoded.
#include <gtest/gtest.h>

#include "pdbt/logic/sarif.hpp"

namespace pdbt::logic::sarif {
namespace {

TEST(SarifUri, AnAbsolutePathIsAFileUriWithoutABase) {
  auto location = artifact_location("/home/ci/mission/rules.policy");
  EXPECT_EQ(location["uri"], "file:///home/ci/mission/rules.policy");
  EXPECT_FALSE(location.contains("uriBaseId"));
}

TEST(SarifUri, ARelativePathStaysRelativeUnderSrcRoot) {
  auto location = artifact_location("specs/house_search/policies.policy");
  EXPECT_EQ(location["uri"], "specs/house_search/policies.policy");
  EXPECT_EQ(location["uriBaseId"], "%SRCROOT%");
}

TEST(SarifUri, SpacesHashesAndNonAsciiArePercentEncoded) {
  EXPECT_EQ(uri_of("/tmp/my rules#1?.policy"), "file:///tmp/my%20rules%231%3F.policy");
  EXPECT_EQ(uri_of("r\xC3\xA8gles.policy"), "r%C3%A8gles.policy");
  EXPECT_EQ(uri_of("100%.policy"), "100%25.policy");
}

TEST(SarifUri, ARelativePathWithAColonIsNotReadAsAScheme) {
  EXPECT_EQ(uri_of("c:rules.policy"), "./c:rules.policy");
  EXPECT_EQ(uri_of("dir/c:rules.policy"), "dir/c:rules.policy");
}

TEST(SarifDriver, NamesTheVersionAndAnAbsoluteInformationUri) {
  auto d = driver("pdbt", nlohmann::ordered_json::array());
  EXPECT_EQ(d["version"], d["semanticVersion"]);
  EXPECT_FALSE(d["version"].get<std::string>().empty());
  const std::string info = d["informationUri"];
  EXPECT_NE(info.find("://"), std::string::npos) << info;
}

}  // namespace
}  // namespace pdbt::logic::sarif
