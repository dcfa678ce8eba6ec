#pragma once

// Tokens of Coniectura's CGA dialect, as produced by lang::Lexer.

#include <cstdint>
#include <string_view>

#include "core/base/file_loc.h"

namespace coniectura::lang {

using base::FileLoc;

enum class TokenKind : uint8_t {
    // Literals and names.
    Identifier,  // `Floor`, `scope.sx`, `imp.Rule`: dots inside one token
    Number,      // `3`, `.6`, `1e-10`
    String,      // `"…"`; `text` keeps the quotes and escapes (see UnescapeString)

    // Keywords.
    Attr,
    Const,
    Import,
    Style,
    Extends,
    Version,
    Case,
    Else,
    Nil,
    True,
    False,

    // Operators and punctuation.
    Arrow,         // -->
    EqualEqual,    // ==
    BangEqual,     // !=
    LessEqual,     // <=
    GreaterEqual,  // >=
    Less,          // <
    Greater,       // >
    AndAnd,        // &&
    OrOr,          // ||
    Bang,          // !
    Plus,          // +
    Minus,         // -
    Star,          // *
    Slash,         // /
    Percent,       // %
    Equal,         // =
    Colon,         // :
    Pipe,          // |
    Comma,         // ,
    Semicolon,     // ;
    LeftParen,     // (
    RightParen,    // )
    LeftBrace,     // {
    RightBrace,    // }
    LeftBracket,   // [
    RightBracket,  // ]
    At,            // @
    Dot,           // `.` not followed by a name: the leaf mark of `Floor.`
    Tilde,         // ~ floating size prefix
    Quote,         // ' relative size prefix
    Caret,         // ^ only in annotation arguments: @Handle(shape=Wall^2)

    EndOfFile,
    Error,  // `text` is the message; `loc` points at the offending character
};

struct Token {
    TokenKind kind = TokenKind::EndOfFile;
    // The first token on its line (only whitespace and comments before it).
    bool firstOnLine = false;
    // A lexical error (reported on its own) stands right before this token.
    bool afterLexError = false;
    FileLoc loc;
    // The lexeme as written, a view into the source; the message for Error tokens.
    std::string_view text;
    double number = 0;  // Number: its value
};

// A comment, kept aside from the token stream so the parser can attach it.
struct Comment {
    FileLoc loc;           // of its first character
    int32_t endLine = 0;   // line of its last character (block comments span lines)
    bool ownLine = false;  // no token precedes it on its line
    bool block = false;    // `/* … */` rather than `//` or `#`
    // Index in the token list of the first token after the comment.
    uint32_t nextToken = 0;
    std::string_view text;  // as written, markers included
};

}  // namespace coniectura::lang
