#pragma once

#include "diagnostic.h"
#include "lexer.h"

#include <optional>
#include <string>

namespace fdp::vrml {

// Why a skip stopped: either an error at `pos` with its whole message, or, when `atNextToken`, "expected
// <message>" at the lexer's next token, for the parser to complete with what it found there.
struct SkipProblem {
    bool atNextToken = false;
    SourcePos pos;
    std::string message;
};

// After an opening '{' or '[' has been consumed: skips to its partner. Nesting is counted, not recursed into,
// so any depth is safe. Returns the problem when the file ends first or a bracket closes the wrong block.
std::optional<SkipProblem> skipBalanced(Lexer& lex, char open);

// The value of a field the reader does not keep: a bracketed list, NULL, USE name, [DEF name] Type { ... }, a
// string, a run of numbers, TRUE or FALSE; inside a PROTO body (`isAllowed`) also `IS name`. A DEF inside the
// value binds no name.
std::optional<SkipProblem> skipFieldValue(Lexer& lex, bool isAllowed);

}  // namespace fdp::vrml
