// vtkStrutPatternSource and its core: periodic at the image's edges (a
// strut leaving one edge goes on at the other, and a wider image of the
// same cells continues the narrower one), the struts as wide as asked
// (measured across a helical strut), plausible strut shares, and one error
// and an empty image on bad parameters.
#include "viStrutPattern.h"
#include "viTestUtilities.h"

#include <vtkStrutPatternSource.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{

vi::StrutPattern Make(vi::StrutPatternKind kind, int width, int height, int around, int along, double strut = 12.0)
{
  vi::StrutPatternParameters parameters;
  parameters.Kind = kind;
  parameters.Width = width;
  parameters.Height = height;
  parameters.CellsAround = around;
  parameters.CellsAlong = along;
  parameters.StrutWidth = strut;
  const vi::StrutPatternResult result = vi::MakeStrutPattern(parameters);
  EXPECT_TRUE(result.Error.empty()) << result.Error;
  return result.Pattern;
}

const vi::StrutPatternKind Kinds[] = { vi::StrutPatternKind::Diamond, vi::StrutPatternKind::ZigzagRings,
  vi::StrutPatternKind::Helix };

} // namespace

TEST(StrutPattern, WrapsAtEveryEdge)
{
  for (vi::StrutPatternKind kind : Kinds)
  {
    const vi::StrutPattern pattern = Make(kind, 480, 360, 6, 3);
    // Twice as wide with twice the cells: its right half is the left
    // image again, column W continuing column W - 1 as column 0 does.
    const vi::StrutPattern wide = Make(kind, 960, 360, 12, 3);
    const vi::StrutPattern tall = Make(kind, 480, 720, 6, 6);
    int differences = 0;
    for (int j = 0; j < 360; ++j)
    {
      for (int i = 0; i < 480; ++i)
      {
        differences += wide.At(i + 480, j) != pattern.At(i, j);
        differences += wide.At(i, j) != pattern.At(i, j);
        differences += tall.At(i, j + 360) != pattern.At(i, j);
      }
    }
    EXPECT_EQ(differences, 0) << static_cast<int>(kind);
    // Struts do cross both edges (the comparison above means something).
    int edgeStruts = 0;
    for (int j = 0; j < 360; ++j)
    {
      edgeStruts += pattern.At(479, j) != 0.0 && pattern.At(480, j) != 0.0;
    }
    for (int i = 0; i < 480; ++i)
    {
      edgeStruts += pattern.At(i, 359) != 0.0 && pattern.At(i, 360) != 0.0;
    }
    EXPECT_GT(edgeStruts, 20);
  }
}

TEST(StrutPattern, HelixStrutIsAsWideAsAsked)
{
  // Cells of 80 x 120 pixels: helical struts of slope 1.5, which a row
  // crosses over width * sqrt(1 + 1.5^2) / 1.5 pixels.
  for (double strut : { 10.0, 12.0, 16.0 })
  {
    const vi::StrutPattern pattern = Make(vi::StrutPatternKind::Helix, 480, 480, 6, 4, strut);
    double runs = 0.0, total = 0.0;
    for (int j = 0; j < 480; ++j)
    {
      // From a background pixel once around, so that a run across the
      // edge counts once, whole.
      int first = 0;
      while (pattern.At(first, j) != 0.0)
      {
        ++first;
      }
      int run = 0;
      for (int i = first; i <= first + 480; ++i)
      {
        if (pattern.At(i, j) != 0.0)
        {
          ++run;
        }
        else if (run > 0)
        {
          total += run;
          runs += 1.0;
          run = 0;
        }
      }
    }
    ASSERT_GT(runs, 0.0);
    const double slope = 1.5;
    const double across = total / runs * slope / std::sqrt(1.0 + slope * slope);
    EXPECT_NEAR(across, strut, 0.02 * strut);
    EXPECT_DOUBLE_EQ(runs, 480.0 * 6); // six struts cross every row
    // The share: width times the struts' length over the image's area.
    const double length = 24 * std::hypot(80.0, 120.0);
    EXPECT_NEAR(pattern.StrutShare(), strut * length / (480.0 * 480.0), 0.02 * pattern.StrutShare());
    std::cout << "helix strut of " << strut << " pixels measured " << across << " across\n";
  }
}

TEST(StrutPattern, SharesArePlausible)
{
  // Diamonds: four struts of 72.1 pixels per 80 x 120 cell, less their
  // crossings; zigzag rings: four ring struts of 70.6 and a bridge of 60.2.
  const vi::StrutPattern diamond = Make(vi::StrutPatternKind::Diamond, 480, 480, 6, 4);
  const double diamondBound = 12.0 * 4 * std::hypot(40.0, 60.0) / (80.0 * 120.0);
  EXPECT_LT(diamond.StrutShare(), diamondBound);
  EXPECT_GT(diamond.StrutShare(), 0.8 * diamondBound);
  const vi::StrutPattern rings = Make(vi::StrutPatternKind::ZigzagRings, 480, 480, 6, 4);
  const double ringsBound = 12.0 * (4 * std::hypot(20.0, 66.0) + std::hypot(20.0, 66.0)) / (80.0 * 120.0);
  EXPECT_LT(rings.StrutShare(), ringsBound);
  EXPECT_GT(rings.StrutShare(), 0.7 * ringsBound);
  std::cout << "shares: diamond " << diamond.StrutShare() << " (bound " << diamondBound << "), zigzag rings "
            << rings.StrutShare() << " (bound " << ringsBound << ")\n";
  // Open cells: above each ring's first crown (80 x 120 cells: at x 20,
  // y 72) a bridge leaves for the next ring's trough; above its second
  // (x 60) nothing.
  for (int a = 0; a < 6; ++a)
  {
    for (int b = 0; b < 4; ++b)
    {
      EXPECT_NE(rings.At(80 * a + 30, 120 * b + 99), 0.0) << a << " " << b; // the bridge's middle
      EXPECT_EQ(rings.At(80 * a + 60, 120 * b + 72 + 18), 0.0) << a << " " << b;
    }
  }
}

TEST(StrutPatternSource, MakesAFloatImageOfTheCore)
{
  vtkNew<vtkStrutPatternSource> source;
  source->SetPatternToZigzagRings();
  source->SetDimensions(300, 200);
  source->SetCellsAround(5);
  source->SetCellsAlong(2);
  source->SetStrutWidth(11.0);
  source->Update();
  vtkImageData* image = source->GetOutput();
  int dimensions[3];
  image->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 300);
  EXPECT_EQ(dimensions[1], 200);
  EXPECT_EQ(dimensions[2], 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_EQ(scalars->GetDataType(), VTK_FLOAT);
  const vi::StrutPattern pattern = Make(vi::StrutPatternKind::ZigzagRings, 300, 200, 5, 2, 11.0);
  for (int j = 0; j < 200; ++j)
  {
    for (int i = 0; i < 300; ++i)
    {
      ASSERT_EQ(scalars->GetComponent(j * 300 + i, 0), pattern.At(i, j));
    }
  }
}

TEST(StrutPatternSource, BadParametersGiveOneErrorAndAnEmptyImage)
{
  struct Case
  {
    int Width, Height, Around, Along;
    double Strut;
  };
  for (const Case& c : { Case{ 480, 480, 0, 4, 12.0 }, Case{ 1, 480, 6, 4, 12.0 }, Case{ 480, 480, 6, 4, -1.0 },
         Case{ 120, 120, 6, 4, 30.0 } })
  {
    vtkNew<vtkStrutPatternSource> source;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(source);
    source->SetDimensions(c.Width, c.Height);
    source->SetCellsAround(c.Around);
    source->SetCellsAlong(c.Along);
    source->SetStrutWidth(c.Strut);
    source->Update();
    EXPECT_EQ(messages->Errors.size(), 1u);
    EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0);
  }
  vtkNew<vtkStrutPatternSource> coarse;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(coarse);
  coarse->SetStrutWidth(6.0);
  coarse->Update();
  EXPECT_TRUE(messages->Errors.empty());
  EXPECT_EQ(messages->Warnings.size(), 1u); // fewer than the paper's 10 pixels
  EXPECT_GT(coarse->GetOutput()->GetNumberOfPoints(), 0);
}
