#include "core/lang/lexer.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <system_error>
#include <utility>

namespace coniectura::lang {

namespace {

bool IsDigit(char c) {
    return c >= '0' && c <= '9';
}
bool IsIdentStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsIdentChar(char c) {
    return IsIdentStart(c) || IsDigit(c);
}

// Tokens of one character that never start a longer one; Error for the others.
TokenKind SingleCharKind(char c) {
    switch (c) {
    case '(': return TokenKind::LeftParen;
    case ')': return TokenKind::RightParen;
    case '{': return TokenKind::LeftBrace;
    case '}': return TokenKind::RightBrace;
    case '[': return TokenKind::LeftBracket;
    case ']': return TokenKind::RightBracket;
    case ',': return TokenKind::Comma;
    case ';': return TokenKind::Semicolon;
    case ':': return TokenKind::Colon;
    case '@': return TokenKind::At;
    case '.': return TokenKind::Dot;
    case '~': return TokenKind::Tilde;
    case '\'': return TokenKind::Quote;
    case '+': return TokenKind::Plus;
    case '*': return TokenKind::Star;
    case '/': return TokenKind::Slash;
    case '%': return TokenKind::Percent;
    case '^': return TokenKind::Caret;
    default: return TokenKind::Error;
    }
}

struct Keyword {
    std::string_view text;
    TokenKind kind;
};

constexpr Keyword kKeywords[] = {
    {"attr", TokenKind::Attr},   {"const", TokenKind::Const},     {"import", TokenKind::Import},
    {"style", TokenKind::Style}, {"extends", TokenKind::Extends}, {"version", TokenKind::Version},
    {"case", TokenKind::Case},   {"else", TokenKind::Else},       {"NIL", TokenKind::Nil},
    {"true", TokenKind::True},   {"false", TokenKind::False},
};

bool IsBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

std::string_view Trim(std::string_view s) {
    size_t b = 0, e = s.size();
    while (b < e && IsBlank(s[b])) ++b;
    while (e > b && IsBlank(s[e - 1])) --e;
    return s.substr(b, e - b);
}

}  // namespace

Lexer::Lexer(std::string_view source, std::string_view file)
    : source_(source), file_(base::InternFileName(file)) {
    if (source_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = lineStart_ = 3;  // UTF-8 byte-order mark
}

void Lexer::AdvanceTo(size_t end) {
    for (; pos_ < end; ++pos_) {
        if (source_[pos_] == '\n') ++line_, lineStart_ = pos_ + 1;
    }
}

FileLoc Lexer::LocAt(size_t offset) const {
    return FileLoc{file_, line_, static_cast<int32_t>(offset - lineStart_ + 1)};
}

Token Lexer::Make(TokenKind kind, size_t start) {
    Token t;
    t.kind = kind;
    t.loc = LocAt(start);
    t.text = source_.substr(start, pos_ - start);
    t.firstOnLine = t.loc.line != lastTokenLine_;
    t.afterLexError = pendingError_;
    pendingError_ = false;
    lastTokenLine_ = t.loc.line;
    ++tokenCount_;
    return t;
}

Token Lexer::MakeError(size_t at, std::string message) {
    Token t;
    t.kind = TokenKind::Error;
    t.loc = LocAt(at);
    messages_.push_back(std::move(message));
    t.text = messages_.back();
    lastTokenLine_ = line_;
    pendingError_ = true;
    return t;
}

// Skips whitespace and comments, recording the comments. Stops at an
// unterminated block comment (Next reports it).
void Lexer::SkipTrivia() {
    while (!AtEnd()) {
        char c = Peek();
        if (c == '\n') {
            AdvanceTo(pos_ + 1);
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++pos_;
        } else if (c == '#' || (c == '/' && (Peek(1) == '/' || Peek(1) == '*'))) {
            if (!SkipComment()) return;
        } else {
            return;
        }
    }
}

// Records the comment at pos_; false (and pos_ unchanged) when it is an
// unterminated block comment.
bool Lexer::SkipComment() {
    size_t start = pos_;
    Comment comment;
    comment.loc = LocAt(start);
    comment.ownLine = comment.loc.line != lastTokenLine_;
    comment.nextToken = tokenCount_;
    if (Peek() == '/' && Peek(1) == '*') {
        size_t end = source_.find("*/", pos_ + 2);
        if (end == std::string_view::npos) return false;
        comment.block = true;
        AdvanceTo(end + 2);
    } else {
        size_t end = source_.find('\n', pos_);
        pos_ = end == std::string_view::npos ? source_.size() : end;
    }
    comment.endLine = line_;
    comment.text = source_.substr(start, pos_ - start);
    comments_.push_back(comment);
    return true;
}

Token Lexer::Next() {
    SkipTrivia();
    size_t start = pos_;
    if (AtEnd()) {
        Token t = Make(TokenKind::EndOfFile, start);
        --tokenCount_;  // EndOfFile repeats; count it once (LexAll stores one)
        t.firstOnLine = true;
        return t;
    }
    char c = source_[pos_];
    if (c == '/' && Peek(1) == '*') {
        // SkipTrivia stopped here: the comment runs to the end of the file.
        FileLoc loc = LocAt(start);
        AdvanceTo(source_.size());
        Token t = MakeError(start, "unterminated block comment");
        t.loc = loc;
        return t;
    }
    if (IsIdentStart(c)) return LexIdentifier(start);
    if (IsDigit(c) || (c == '.' && IsDigit(Peek(1)))) return LexNumber(start);
    if (c == '"') return LexString(start);
    if (TokenKind kind = SingleCharKind(c); kind != TokenKind::Error) {
        ++pos_;
        return Make(kind, start);
    }
    // Two-character operators.
    auto either = [&](char second, TokenKind two, TokenKind one) {
        bool pair = Peek(1) == second;
        pos_ += pair ? 2 : 1;
        return Make(pair ? two : one, start);
    };
    switch (c) {
    case '-':
        if (Peek(1) == '-' && Peek(2) == '>') {
            pos_ += 3;
            return Make(TokenKind::Arrow, start);
        }
        ++pos_;
        return Make(TokenKind::Minus, start);
    case '=': return either('=', TokenKind::EqualEqual, TokenKind::Equal);
    case '!': return either('=', TokenKind::BangEqual, TokenKind::Bang);
    case '<': return either('=', TokenKind::LessEqual, TokenKind::Less);
    case '>': return either('=', TokenKind::GreaterEqual, TokenKind::Greater);
    case '|': return either('|', TokenKind::OrOr, TokenKind::Pipe);
    case '&':
        if (Peek(1) == '&') {
            pos_ += 2;
            return Make(TokenKind::AndAnd, start);
        }
        ++pos_;
        return MakeError(start, "unexpected character '&' (the 'and' operator is '&&')");
    default: break;
    }
    pos_ = start;
    return LexUnexpected(start);
}

Token Lexer::LexUnexpected(size_t start) {
    auto byte = static_cast<unsigned char>(source_[pos_++]);
    // Take a whole UTF-8 sequence so one stray character gives one error.
    if (byte >= 0xC0) {
        while (!AtEnd() && (static_cast<unsigned char>(Peek()) & 0xC0) == 0x80) ++pos_;
    }
    std::string shown;
    if (byte < 0x20 || byte == 0x7F) {
        static const char kHex[] = "0123456789abcdef";
        shown = std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
    } else {
        shown = std::string(source_.substr(start, pos_ - start));
    }
    return MakeError(start, "unexpected character '" + shown + "'");
}

Token Lexer::LexIdentifier(size_t start) {
    while (true) {
        while (IsIdentChar(Peek())) ++pos_;
        // `scope.sx` is one name; `Floor.` is a name and a leaf mark.
        if (Peek() == '.' && IsIdentStart(Peek(1))) {
            ++pos_;
            continue;
        }
        break;
    }
    std::string_view text = source_.substr(start, pos_ - start);
    for (const Keyword &k : kKeywords) {
        if (k.text == text) return Make(k.kind, start);
    }
    return Make(TokenKind::Identifier, start);
}

Token Lexer::LexNumber(size_t start) {
    while (IsDigit(Peek())) ++pos_;
    if (Peek() == '.' && IsDigit(Peek(1))) {
        ++pos_;
        while (IsDigit(Peek())) ++pos_;
    } else if (Peek() == '.' && !IsIdentStart(Peek(1)) && Peek(1) != '.') {
        ++pos_;  // `3.` is 3
    }
    auto skipJunk = [&] {
        while (IsIdentChar(Peek()) || Peek() == '.') ++pos_;
    };
    if (Peek() == 'e' || Peek() == 'E') {
        ++pos_;
        if (Peek() == '+' || Peek() == '-') ++pos_;
        if (!IsDigit(Peek())) {
            skipJunk();
            std::string text(source_.substr(start, pos_ - start));
            return MakeError(start, "malformed number '" + text + "': the exponent has no digits");
        }
        while (IsDigit(Peek())) ++pos_;
    }
    if (IsIdentChar(Peek())) {
        skipJunk();
        std::string text(source_.substr(start, pos_ - start));
        return MakeError(start, "malformed number '" + text + "'");
    }
    std::string_view text = source_.substr(start, pos_ - start);
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range) {
        // Underflow is harmless (the value is 0); overflow would be inf.
        if (text.find("e-") == std::string_view::npos && text.find("E-") == std::string_view::npos)
            return MakeError(start, "number '" + std::string(text) + "' is out of range");
        value = 0;
    } else if (ec != std::errc() || end != text.data() + text.size()) {
        return MakeError(start, "malformed number '" + std::string(text) + "'");
    }
    Token t = Make(TokenKind::Number, start);
    t.number = value;
    return t;
}

Token Lexer::LexString(size_t start) {
    ++pos_;  // opening quote
    size_t badEscape = std::string_view::npos;
    while (true) {
        if (AtEnd() || Peek() == '\n') {
            return MakeError(start, "unterminated string (a string ends on its own line)");
        }
        char c = source_[pos_];
        if (c == '"') break;
        if (c == '\\') {
            char e = Peek(1);
            if (e != '"' && e != '\\' && e != 'n' && e != 't' &&
                badEscape == std::string_view::npos)
                badEscape = pos_;
            if (e == '\n' || e == '\0') {
                ++pos_;
                continue;  // reported as unterminated
            }
            pos_ += 2;
            continue;
        }
        ++pos_;
    }
    ++pos_;  // closing quote
    if (badEscape != std::string_view::npos) {
        std::string seq(source_.substr(badEscape, 2));
        return MakeError(badEscape, "unknown escape sequence '" + seq +
                                        "' in string (known: \\\" \\\\ \\n \\t)");
    }
    return Make(TokenKind::String, start);
}

LexedFile LexAll(std::string_view source, std::string_view file) {
    LexedFile out;
    Lexer lexer(source, file);
    out.tokens.reserve(source.size() / 4 + 8);
    while (true) {
        Token t = lexer.Next();
        if (t.kind == TokenKind::Error) {
            out.errors.push_back({base::Severity::Error, t.loc, std::string(t.text)});
            continue;
        }
        out.tokens.push_back(t);
        if (t.kind == TokenKind::EndOfFile) break;
    }
    out.comments = lexer.TakeComments();
    return out;
}

std::string UnescapeString(std::string_view lexeme) {
    std::string_view body = lexeme.size() >= 2 ? lexeme.substr(1, lexeme.size() - 2) : lexeme;
    std::string out;
    out.reserve(body.size());
    for (size_t i = 0; i < body.size(); ++i) {
        char c = body[i];
        if (c == '\\' && i + 1 < body.size()) {
            char e = body[++i];
            switch (e) {
            case 'n': out += '\n'; break;
            case 't': out += '\t'; break;
            case '"': out += '"'; break;
            case '\\': out += '\\'; break;
            default: out += '\\'; out += e;
            }
        } else {
            out += c;
        }
    }
    return out;
}

std::vector<std::string> CommentLines(const Comment &comment) {
    std::vector<std::string> lines;
    std::string_view text = comment.text;
    if (!comment.block) {
        text.remove_prefix(text[0] == '#' ? 1 : 2);
        lines.emplace_back(Trim(text));
        return lines;
    }
    text = text.substr(2, text.size() - 4);
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = Trim(text.substr(start, end - start));
        if (!line.empty() && line[0] == '*') line = Trim(line.substr(1));  // ` * ` and `/**`
        lines.emplace_back(line);
        start = end + 1;
    }
    while (lines.size() > 1 && lines.back().empty()) lines.pop_back();
    while (lines.size() > 1 && lines.front().empty()) lines.erase(lines.begin());
    return lines;
}

std::string CommentAsWritten(const Comment &comment) {
    std::vector<std::string_view> lines;
    std::string_view text = comment.text;
    for (size_t start = 0; start <= text.size();) {
        size_t end = std::min(text.find('\n', start), text.size());
        std::string_view line = text.substr(start, end - start);
        while (!line.empty() && IsBlank(line.back())) line.remove_suffix(1);
        lines.push_back(line);
        start = end + 1;
    }
    // The indentation to drop: the comment's own, where every non-blank
    // continuation line has at least that much.
    size_t indent = static_cast<size_t>(std::max(comment.loc.col - 1, 0));
    for (size_t i = 1; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        size_t n = 0;
        while (n < lines[i].size() && (lines[i][n] == ' ' || lines[i][n] == '\t')) ++n;
        indent = std::min(indent, n);
    }
    std::string out(lines[0]);
    for (size_t i = 1; i < lines.size(); ++i) {
        out += '\n';
        if (!lines[i].empty()) out += lines[i].substr(indent);
    }
    return out;
}

}  // namespace coniectura::lang
