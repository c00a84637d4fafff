// The rule for node and component names (framework/core/NameRule.h): valid
// UTF-8, no '/', no "..", no control character, at most 255 bytes. It is
// applied when a name is added to a node, so a scene with a bad name fails
// at load time with file:line, not in the JSON writer at the end of a run.

#include <gtest/gtest.h>

#include "framework/core/NameRule.h"
#include "framework/io/SceneLoader.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

TEST(NameRule, AcceptsIdentifiersAndUnicode) {
    for (const char* name : {"ring", "left_hand2", "Hand-A", "a.b", "σ", "\xE2\x82\xAC" /* euro sign */,
                             "\xF0\x9F\x98\x80" /* U+1F600 */, ""})
        EXPECT_EQ(nameProblem(name), std::nullopt) << name;
    EXPECT_EQ(nameProblem(std::string(maxNameBytes, 'x')), std::nullopt);
}

TEST(NameRule, RefusesPathsControlCharactersAndLongNames) {
    EXPECT_EQ(nameProblem("a/b").value_or(""), "holds a '/' (names are path segments: '/' separates them)");
    EXPECT_EQ(nameProblem("..").value_or(""), "holds \"..\" (it would read as the parent in a path)");
    EXPECT_EQ(nameProblem("x..y").value_or(""), "holds \"..\" (it would read as the parent in a path)");
    EXPECT_EQ(nameProblem("a\nb").value_or(""), "holds the control character 0x0A");
    EXPECT_EQ(nameProblem("a\x7F").value_or(""), "holds the control character 0x7F");
    EXPECT_EQ(nameProblem(std::string(maxNameBytes + 1, 'x')).value_or(""),
              "is 256 bytes long; names are at most 255 bytes");
}

TEST(NameRule, RefusesEveryKindOfInvalidUtf8) {
    const struct {
        std::string text;
        std::size_t offset;
    } cases[] = {
        {"a\xFF", 1},            // never valid
        {"\x80", 0},             // a lone continuation byte
        {"ab\xC3", 2},           // truncated 2-byte sequence
        {"\xC0\xAF", 0},         // overlong '/'
        {"\xE0\x80\xAF", 0},     // overlong 3-byte
        {"\xED\xA0\x80", 0},     // UTF-16 surrogate U+D800
        {"\xF4\x90\x80\x80", 0}, // above U+10FFFF
        {"ok\xE2\x82", 2},       // truncated 3-byte
        {"\xE2\x28\xA1", 0},     // bad continuation
    };
    for (const auto& c : cases) {
        EXPECT_EQ(firstInvalidUtf8(c.text), c.offset) << printableName(c.text);
        EXPECT_NE(nameProblem(c.text).value_or("").find("is not valid UTF-8"), std::string::npos);
    }
}

TEST(NameRule, PrintableNameEscapesWhatATerminalCannotShow) {
    EXPECT_EQ(printableName("a\xFF"
                            "b\tc"),
              "a\\xFFb\\x09c");
    EXPECT_EQ(printableName("σ"), "σ");
    EXPECT_EQ(printableName(std::string(100, 'x')), std::string(64, 'x') + "...(100 bytes)");
}

std::string loadError(const std::string& xml) {
    try {
        test::makeSimulation(xml, "names.xml");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(NameRule, TheLoaderRefusesBadNamesAtTheirLine) {
    const std::string invalid =
        loadError("<Node name=\"root\">\n  <MechanicalObject name=\"a\xFF\" position=\"0 0 0\"/>\n</Node>");
    EXPECT_NE(invalid.find("names.xml:2: error: /root/a\\xFF: the name 'a\\xFF' is not valid UTF-8 (byte 0xFF at "
                           "offset 1)"),
              std::string::npos)
        << invalid;
    EXPECT_NE(loadError("<Node name=\"root\">\n\n  <Node name=\"../up\"/>\n</Node>")
                  .find("names.xml:3: error: /root: the name '../up' holds a '/'"),
              std::string::npos);
    EXPECT_NE(loadError("<Node name=\"r/oot\">\n</Node>").find("names.xml:1: error: the name 'r/oot' holds a '/'"),
              std::string::npos);
}

TEST(NameRule, NodesRefuseBadNamesAddedInCode) {
    Node root("root");
    EXPECT_THROW(root.addChild(std::make_unique<Node>("a/b")), ComponentError);
    EXPECT_NO_THROW(root.addChild(std::make_unique<Node>("a")));
    EXPECT_EQ(root.child("a")->path(), "/root/a");
}

} // namespace
} // namespace flexgraph
