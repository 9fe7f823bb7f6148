#include "value_skip.h"

#include <vector>

namespace fdp::vrml {

namespace {

SkipProblem expected(std::string what) { return {true, {}, std::move(what)}; }

}  // namespace

std::optional<SkipProblem> skipBalanced(Lexer& lex, char open)
{
    std::vector<char> stack{open == '{' ? '}' : ']'};
    const SourcePos start = lex.pos();
    while (!stack.empty()) {
        switch (lex.peek()) {
            case Lexer::Token::End:
                return SkipProblem{false, lex.pos(),
                                   std::string("expected '") + stack.back() + "' to close the block opened near line " +
                                       std::to_string(start.line) + " but found the end of the file"};
            case Lexer::Token::OpenBrace:
                lex.accept('{');
                stack.push_back('}');
                break;
            case Lexer::Token::OpenBracket:
                lex.accept('[');
                stack.push_back(']');
                break;
            case Lexer::Token::CloseBrace:
            case Lexer::Token::CloseBracket: {
                const char c = lex.peek() == Lexer::Token::CloseBrace ? '}' : ']';
                if (c != stack.back())
                    return expected(std::string("'") + stack.back() + "'");
                lex.accept(c);
                stack.pop_back();
                break;
            }
            case Lexer::Token::String: {
                std::string s;
                if (!lex.readString(s))
                    return expected("a closing '\"'");
                break;
            }
            default: lex.skipToken(); break;
        }
    }
    return std::nullopt;
}

std::optional<SkipProblem> skipFieldValue(Lexer& lex, bool isAllowed)
{
    if (lex.accept('['))
        return skipBalanced(lex, '[');
    switch (lex.peek()) {
        case Lexer::Token::String: {
            std::string s;
            if (!lex.readString(s))
                return expected("a closing '\"'");
            return std::nullopt;
        }
        case Lexer::Token::Number:
            while (lex.peek() == Lexer::Token::Number)
                lex.skipToken();
            return std::nullopt;
        case Lexer::Token::Identifier: {
            if (lex.acceptKeyword("TRUE") || lex.acceptKeyword("FALSE") || lex.acceptKeyword("NULL"))
                return std::nullopt;
            std::string word;
            if (lex.acceptKeyword("USE")) {
                if (!lex.readIdentifier(word))
                    return expected("a name after USE");
                return std::nullopt;
            }
            const SourcePos pos = lex.pos();
            if (lex.acceptKeyword("IS")) {
                if (!isAllowed)
                    return SkipProblem{false, pos, "IS is only allowed inside a PROTO body"};
                if (!lex.readIdentifier(word))
                    return expected("an interface field name after IS");
                return std::nullopt;
            }
            if (lex.acceptKeyword("DEF") && !lex.readIdentifier(word))
                return expected("a name after DEF");
            if (!lex.readIdentifier(word) || !lex.accept('{'))
                return expected("a value");
            return skipBalanced(lex, '{');
        }
        default: return expected("a value");
    }
}

}  // namespace fdp::vrml
