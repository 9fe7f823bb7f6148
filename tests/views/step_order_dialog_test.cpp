// The step order dialog's logic: normalising an order, moving a selection, resetting.
#include "views/step_order_dialog.h"

#include "document/document.h"

#include <QListWidget>
#include <QPushButton>

#include <gtest/gtest.h>

namespace fdp {
namespace {

std::vector<FeaturePointId> ids(std::initializer_list<const char*> texts)
{
    std::vector<FeaturePointId> result;
    for (const char* t : texts)
        result.push_back(*parseFeaturePointId(t));
    return result;
}

TEST(StepOrderDialogTest, NormalizingDropsUnknownAndRepeatedIdsAndAppendsTheMissing)
{
    const std::vector<FeaturePointId> order = StepOrderDialog::normalizedOrder(ids({"8.3", "13.1", "8.3", "2.1"}));
    ASSERT_EQ(order.size(), std::size_t(kStandardPointCount));
    EXPECT_EQ(order[0], (FeaturePointId{8, 3}));
    EXPECT_EQ(order[1], (FeaturePointId{2, 1}));
    EXPECT_EQ(order[2], (FeaturePointId{2, 2}));  // then the standard order, without those already placed
    EXPECT_EQ(StepOrderDialog::normalizedOrder({}), Document::standardOrder());
}

TEST(StepOrderDialogTest, ListsEveryPointOnceInTheGivenOrder)
{
    StepOrderDialog dialog(ids({"9.3", "8.1"}));
    EXPECT_EQ(dialog.list()->count(), kStandardPointCount);
    EXPECT_TRUE(dialog.list()->item(0)->text().startsWith("9.3"));
    EXPECT_TRUE(dialog.list()->item(0)->text().contains("Nose tip"));
    EXPECT_EQ(dialog.order()[1], (FeaturePointId{8, 1}));
}

TEST(StepOrderDialogTest, MovesASelectedBlockAndKeepsItSelected)
{
    StepOrderDialog dialog(Document::standardOrder());
    dialog.selectPoints(ids({"2.3", "2.4"}));  // rows 2 and 3
    dialog.moveSelection(-1);
    std::vector<FeaturePointId> order = dialog.order();
    EXPECT_EQ(std::vector<FeaturePointId>(order.begin(), order.begin() + 4), ids({"2.1", "2.3", "2.4", "2.2"}));
    dialog.moveSelection(-1);
    dialog.moveSelection(-1);  // already at the top: stays
    order = dialog.order();
    EXPECT_EQ(std::vector<FeaturePointId>(order.begin(), order.begin() + 4), ids({"2.3", "2.4", "2.1", "2.2"}));
    EXPECT_EQ(dialog.list()->selectedItems().size(), 2);
    EXPECT_FALSE(dialog.findChild<QPushButton*>("moveUpButton")->isEnabled());
    dialog.moveSelection(+1);
    order = dialog.order();
    EXPECT_EQ(std::vector<FeaturePointId>(order.begin(), order.begin() + 4), ids({"2.1", "2.3", "2.4", "2.2"}));
}

TEST(StepOrderDialogTest, MovingTheLastRowDownKeepsIt)
{
    StepOrderDialog dialog(Document::standardOrder());
    dialog.selectPoints(ids({"11.6"}));
    dialog.moveSelection(+1);
    EXPECT_EQ(dialog.order().back(), (FeaturePointId{11, 6}));
    EXPECT_FALSE(dialog.findChild<QPushButton*>("moveDownButton")->isEnabled());
}

TEST(StepOrderDialogTest, ResetRestoresTheStandardOrder)
{
    StepOrderDialog dialog(ids({"11.6", "10.1"}));
    EXPECT_NE(dialog.order(), Document::standardOrder());
    dialog.findChild<QPushButton*>("resetOrderButton")->click();
    EXPECT_EQ(dialog.order(), Document::standardOrder());
}

}  // namespace
}  // namespace fdp
