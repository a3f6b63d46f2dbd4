#include "FaceClusterBuilder.h"
#include "MeshFixtures.h"

#include <gtest/gtest.h>

using namespace fcr;

namespace
{
FaceClusterTree Built()
{
  const FaceClusterCost cost{ FaceClusterWeights() };
  FaceClusterTree tree;
  FaceClusterBuildReport report;
  FaceClusterBuilder(cost).Build(fixtures::Cube(3), tree, report);
  return tree;
}
} // namespace

TEST(FaceClusterTree, ValidateNamesWhatIsBroken)
{
  ASSERT_EQ(Built().Validate(), "");

  FaceClusterTree tree = Built();
  std::swap(tree.FaceOrder[0], tree.FaceOrder[1]);
  EXPECT_NE(tree.Validate().find("leaf"), std::string::npos);

  tree = Built();
  tree.FaceOrder[5] = tree.FaceOrder[6];
  EXPECT_NE(tree.Validate().find("permutation"), std::string::npos);

  tree = Built();
  tree.Parent[3] = 2; // a parent below its child
  EXPECT_NE(tree.Validate().find("parent"), std::string::npos);

  tree = Built();
  tree.FirstChild.pop_back();
  EXPECT_NE(tree.Validate().find("sizes"), std::string::npos);

  tree = Built();
  tree.FaceEnd[tree.Roots[0]] -= 1;
  EXPECT_NE(tree.Validate().find("range"), std::string::npos);

  tree = Built();
  tree.Roots.push_back(tree.Roots[0]);
  EXPECT_NE(tree.Validate().find("roots"), std::string::npos);
}
