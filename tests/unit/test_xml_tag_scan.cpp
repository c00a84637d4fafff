// The scan that locates a mismatched closing tag (framework/io/XmlTagScan.h),
// and the loader's message built from it: the line of the bad closing tag,
// the element it should close and the line that element opened on.

#include <gtest/gtest.h>

#include "framework/io/SceneLoader.h"
#include "framework/io/XmlTagScan.h"

namespace flexgraph {
namespace {

TEST(XmlTagScan, FindsTheBadClosingTagAndTheOpenElement) {
    const auto bad = xml::findMismatchedClose("<Node name=\"root\">\n<Node name=\"a\">\n\n</Nod>\n</Node>\n");
    ASSERT_TRUE(bad.has_value());
    EXPECT_EQ(bad->line, 4);
    EXPECT_EQ(bad->closing, "Nod");
    EXPECT_EQ(bad->open, "Node");
    EXPECT_EQ(bad->openLine, 2);
}

TEST(XmlTagScan, SkipsCommentsCdataDeclarationsAndQuotedValues) {
    const std::string xml = "<?xml version=\"1.0\"?>\n"
                            "<!DOCTYPE scene [ <!ENTITY x \"</a>\"> ]>\n"
                            "<a>\n"
                            "  <!-- <b> </c> -->\n"
                            "  <b title='1 > 0' other=\"</a>\"/>\n"
                            "  <![CDATA[ </a> <d> ]]>\n"
                            "  <e\n     x=\"1\">\n"
                            "  </f>\n"
                            "</a>\n";
    const auto bad = xml::findMismatchedClose(xml);
    ASSERT_TRUE(bad.has_value());
    EXPECT_EQ(bad->line, 9);
    EXPECT_EQ(bad->closing, "f");
    EXPECT_EQ(bad->open, "e");
    EXPECT_EQ(bad->openLine, 7);
}

TEST(XmlTagScan, ReportsAClosingTagWithNothingOpen) {
    const auto bad = xml::findMismatchedClose("<a/>\n</a>");
    ASSERT_TRUE(bad.has_value());
    EXPECT_EQ(bad->line, 2);
    EXPECT_EQ(bad->open, "");
}

TEST(XmlTagScan, AStrayLessThanInTextIsNotATag) {
    EXPECT_FALSE(xml::findMismatchedClose("<a> 1 < 2 </a>").has_value());
}

TEST(XmlTagScan, TheLoaderRefusesAClosingTagAfterTheRootThatTinyxml2Ignores) {
    Diagnostics notices;
    try {
        loadSceneFromText("<Node name=\"root\">\n</Node>\n</Node>\n", "stray.xml", notices);
        FAIL() << "a stray closing tag was accepted";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "stray.xml:3: error: malformed XML: closing tag </Node> with no element open");
    }
}

TEST(XmlTagScan, WellNestedTextHasNoMismatch) {
    EXPECT_FALSE(xml::findMismatchedClose("<a><b/><c x='>'></c></a>").has_value());
    EXPECT_FALSE(xml::findMismatchedClose("<a><b>").has_value()); // unclosed: another error
    EXPECT_FALSE(xml::findMismatchedClose("").has_value());
}

TEST(XmlTagScan, TheLoaderReportsTheLineOfTheBadClosingTag) {
    Diagnostics notices;
    try {
        loadSceneFromText("<Node name=\"root\">\n  <Node name=\"a\">\n    <MechanicalObject position=\"0 0 0\"/>\n"
                          "  </Nod>\n</Node>\n",
                          "close.xml", notices);
        FAIL() << "a mismatched closing tag was accepted";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()).find("close.xml:4: error: malformed XML: closing tag </Nod> does not match "
                                             "<Node>, opened on line 2; close it with </Node>"),
                  0u)
            << e.what();
    }
}

} // namespace
} // namespace flexgraph
