/// RuleBasedContactManager: SOFA's contact manager whose response is chosen
/// per pair of collision models by an ordered list of rules
/// (Sofa.Component.Collision.Response.Contact).
///
/// `rules` is a list of triples "model1 model2 response", separated by
/// white space. A side is a group number (the model's `group` field holds
/// it), a model's name, or `*` (any model). A rule matches a pair in either
/// order; the first rule that matches gives the response, and a pair no
/// rule matches takes the manager's own `response` and `responseParams`.
/// A rule's response is
///   PenalityContactForceField, FrictionContactConstraint
///                   with SOFA's parameters after '?':
///                   FrictionContactConstraint?mu=0.5
///   default         the manager's own response (flexgraph's name for it)
///   nullptr, null   no contact between the pair (SOFA's name, old and new)
/// SOFA's scene writes rules="default": a single word, which SOFA reads as an
/// incomplete rule and drops, so that every pair takes the manager's
/// response; flexgraph reads it the same way. Any other word count that is
/// not a multiple of three is an error, as is an unknown response.
///
/// SOFA's `variables` (names of fields created at parse time, used in rules
/// as $name$) are refused: write the values in the rules.

#include <sstream>

#include "components/collision/CollisionPipeline.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

class RuleBasedContactManager final : public CollisionResponse {
public:
    Data<std::string> d_rules{this, "rules", "",
                              "ordered rules 'model1 model2 response ...': a side is a group number, a model's "
                              "name or *; the first rule matching a pair (either way round) gives its response "
                              "(PenalityContactForceField, FrictionContactConstraint, with '?mu=...' "
                              "parameters, default, or nullptr: none); unmatched pairs take 'response'"};
    Data<std::string> d_variables{this, "variables", "",
                                  "SOFA's rule variables ($name$ in rules); refused: write the values in the rules"};

    void init(InitContext& ctx) override;
    PairResponse responseFor(const CollisionModel& a, const CollisionModel& b) const override;
    void checkModels(const std::vector<const CollisionModel*>& models, const Component& pipeline) const override;

private:
    /// One side of a rule: any model, a group, or a model's name.
    struct Side {
        bool any = false;
        bool byGroup = false;
        Index group = 0;
        std::string name;
        bool matches(const CollisionModel& m) const;
    };
    struct Rule {
        Side first, second;
        PairResponse response;
    };
    static Side parseSide(const std::string& word, const std::string& where);
    PairResponse parseRuleResponse(const std::string& word, const std::string& where) const;

    std::vector<Rule> rules_;
};

bool RuleBasedContactManager::Side::matches(const CollisionModel& m) const {
    if (any)
        return true;
    if (!byGroup)
        return m.name() == name;
    const std::vector<Index>& groups = m.d_group.value();
    return std::find(groups.begin(), groups.end(), group) != groups.end();
}

RuleBasedContactManager::Side RuleBasedContactManager::parseSide(const std::string& word, const std::string& where) {
    Side side;
    if (word == "*") {
        side.any = true;
        return side;
    }
    // SOFA's reading: a word of digits and '-' is a group number, any other a name.
    if (word.find_first_not_of("-0123456789") != std::string::npos) {
        side.name = word;
        return side;
    }
    side.byGroup = true;
    const std::optional<double> value = text::parseDouble(word);
    if (!value || *value < 0 || *value != static_cast<double>(static_cast<Index>(*value)))
        throw ComponentError(where + ": '" + word + "' is no group number (a model's group is an integer >= 0)");
    side.group = static_cast<Index>(*value);
    return side;
}

PairResponse RuleBasedContactManager::parseRuleResponse(const std::string& word, const std::string& where) const {
    if (word == "default")
        return defaultResponse();
    if (word == "nullptr" || word == "null")
        return {.kind = PairResponse::Kind::None};
    if (word.find('$') != std::string::npos)
        throw ComponentError(where + ": '" + word +
                             "' uses a variable ($name$); variables are not supported, "
                             "write the value in the rule");
    const std::size_t question = word.find('?');
    const std::string name = word.substr(0, question);
    const std::string params = question == std::string::npos ? "" : word.substr(question + 1);
    try {
        return parseResponse(name, params, where);
    } catch (const ComponentError& e) {
        throw ComponentError(std::string(e.what()) + ", or default, or nullptr (no response)");
    }
}

void RuleBasedContactManager::init(InitContext& ctx) {
    CollisionResponse::init(ctx);
    if (!text::trim(d_variables.value()).empty())
        throw ComponentError("variables: SOFA's rule variables are not supported (flexgraph creates no fields "
                             "at parse time); write their values in the rules");
    std::vector<std::string> words;
    std::istringstream in(d_rules.value());
    for (std::string w; in >> w;)
        words.push_back(w);
    rules_.clear();
    if (words.size() == 1 && words.front() == "default")
        return; // SOFA drops the incomplete rule: every pair takes the manager's response
    if (words.size() % 3 != 0) {
        const std::size_t last = words.size() - words.size() % 3;
        std::string tail;
        for (std::size_t i = last; i < words.size(); ++i)
            tail += (tail.empty() ? "" : " ") + words[i];
        throw ComponentError("rules: " + std::to_string(words.size()) +
                             " words do not make rules of three ('model1 model2 response'); rule " +
                             std::to_string(last / 3 + 1) + ", '" + tail + "', is incomplete");
    }
    for (std::size_t i = 0; i < words.size(); i += 3) {
        const std::string where = "rules, rule " + std::to_string(i / 3 + 1) + " ('" + words[i] + " " + words[i + 1] +
                                  " " + words[i + 2] + "')";
        rules_.push_back({.first = parseSide(words[i], where),
                          .second = parseSide(words[i + 1], where),
                          .response = parseRuleResponse(words[i + 2], where)});
    }
}

PairResponse RuleBasedContactManager::responseFor(const CollisionModel& a, const CollisionModel& b) const {
    for (const Rule& rule : rules_)
        if ((rule.first.matches(a) && rule.second.matches(b)) || (rule.first.matches(b) && rule.second.matches(a)))
            return rule.response;
    return defaultResponse();
}

void RuleBasedContactManager::checkModels(const std::vector<const CollisionModel*>& models,
                                          const Component& pipeline) const {
    // A misspelt name would leave its rule silently unused.
    for (std::size_t r = 0; r < rules_.size(); ++r)
        for (const Side* side : {&rules_[r].first, &rules_[r].second}) {
            if (side->any || side->byGroup)
                continue;
            bool found = false;
            for (const CollisionModel* m : models)
                found = found || m->name() == side->name;
            if (!found)
                throw SceneError(location(), path(),
                                 "rules, rule " + std::to_string(r + 1) + ": '" + side->name +
                                     "' names no collision model of " + pipeline.path());
        }
}

const bool registered = registerComponent<RuleBasedContactManager>(
    {.tag = "RuleBasedContactManager",
     .description = "The response to contact chosen per pair of collision models by ordered rules",
     .aliases = {"RuleBasedCollisionResponse"}});

} // namespace
} // namespace flexgraph
