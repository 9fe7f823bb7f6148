#pragma once

// The parser behind parseVrml (parser.h), one per file: statements and nodes (file_parser.cpp), PROTO
// declarations and instances (file_parser_protos.cpp), field values (file_parser_values.cpp). Internal to
// src/vrml.

#include "diagnostic.h"
#include "input.h"
#include "lexer.h"
#include "node.h"
#include "parser.h"
#include "proto_expansion.h"
#include "value_skip.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace fdp::vrml::parsing {

// Names visible while parsing: DEF names are per file or per PROTO body; PROTO names are looked up outwards.
struct Scope {
    Scope* parent = nullptr;
    const ProtoDecl* proto = nullptr;  // set while parsing that PROTO's body (IS is allowed there)
    std::unordered_map<std::string, NodePtr> defs;
    std::unordered_map<std::string, std::shared_ptr<ProtoDecl>> protos;

    std::shared_ptr<ProtoDecl> findProto(const std::string& name) const
    {
        for (const Scope* s = this; s; s = s->parent)
            if (auto it = s->protos.find(name); it != s->protos.end())
                return it->second;
        return nullptr;
    }
};

inline std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// Every parse function returns false exactly when it has appended an error (the first error stops parsing).
class FileParser {
public:
    FileParser(Input& input, const std::string& path, const ParseOptions& options, Diagnostics& diagnostics)
        : m_bomLength(prime(input)), m_lex(input, m_bomLength), m_input(input), m_path(path), m_options(options),
          m_diagnostics(diagnostics)
    {}

    bool run(ParsedFile& out);

private:
    // The one warning about X3D metadata learns at the end how many there were.
    void noteMetadataCount();

    // ---- diagnostics -------------------------------------------------------------------------------------
    bool error(SourcePos pos, std::string message);
    // "expected X but found Y" at the next token; a lexer problem ("invalid number") takes precedence.
    bool expected(const std::string& what);
    void warning(SourcePos pos, std::string message);

    // ---- header --------------------------------------------------------------------------------------------
    // Brings the first bytes into the window before the lexer starts; returns the length of a UTF-8 BOM.
    static std::size_t prime(Input& input);
    bool checkHeader();

    // ---- statements ----------------------------------------------------------------------------------------
    // Statements up to the end of the input, or up to the closing brace of a PROTO body when insideBraces.
    bool parseStatements(Scope& scope, std::vector<NodePtr>& nodes, std::vector<Route>& routes, bool insideBraces,
                         int depth);
    bool parseStatement(Scope& scope, std::vector<NodePtr>& nodes, std::vector<Route>& routes, int depth);
    // node.field, as ROUTE names its ends; a bare name is reported where it stands.
    bool readRouteEnd(std::string& node, std::string& field, const char* what);
    bool parseRoute(std::vector<Route>& routes);
    // DEF name node | USE name | node; `out` stays null for a skipped node.
    bool parseNodeStatement(Scope& scope, NodePtr& out, int depth);
    bool parseNode(Scope& scope, const std::string& type, SourcePos pos, NodePtr& out, int depth);
    // After a field name: `IS interfaceField` inside a PROTO body, or the value.
    bool parseFieldBody(Scope& scope, Node& node, std::string_view name, FieldType type, FieldKind kind, SourcePos pos,
                        int depth);
    bool isInterfaceKeyword();
    bool readFieldType(FieldType& type);
    // Script { field SFFloat x 1  eventIn SFTime t  eventOut SFBool b }
    bool parseScriptDeclaration(Scope& scope, Node& node, int depth);

    // ---- PROTO -----------------------------------------------------------------------------------------------
    bool parseInterface(ProtoDecl& proto, Scope& scope, bool external, int depth);
    bool parseProto(Scope& scope, int depth);
    bool parseExternProto(Scope& scope);
    bool parseProtoInstance(Scope& scope, const ProtoDecl& proto, SourcePos pos, NodePtr& out, int depth);

    // ---- values ----------------------------------------------------------------------------------------------
    bool parseValue(Scope& scope, FieldType type, FieldValue& v, const std::string& name, int depth);
    // Large arrays take the scratch buffer itself (no copy of 20 MB of indices); small ones are copied, so the
    // scratch keeps its capacity for the next field.
    template <typename T>
    static void adopt(std::vector<T>& scratch, std::vector<T>& target);
    bool failValue(FieldType type, const std::string& name);
    // One element when !bracketed, else elements up to ']'.
    bool parseElements(Scope& scope, FieldType type, FieldValue& v, const std::string& name, int depth, bool bracketed);
    // The kinds of elements: an array of SF/MFFloat, SF/MFVec*f, SF/MFColor or SF/MFRotation numbers after '['
    // (read in bulk), one tuple of them, an MFInt32 array after '[' (read in bulk), one integer, and times,
    // strings and nodes (one, or up to ']' when bracketed).
    bool parseFloatArray(FieldType type, FieldValue& v, const std::string& name);
    bool parseFloatTuple(FieldType type, int perElement, FieldValue& v, const std::string& name);
    bool parseIntArray(FieldValue& v, const std::string& name);
    bool parseIntElement(FieldValue& v, const std::string& name, bool bracketed);
    bool parseTimes(FieldValue& v, const std::string& name, bool bracketed);
    bool parseStrings(FieldValue& v, const std::string& name, bool bracketed);
    bool parseNodes(Scope& scope, FieldValue& v, const std::string& name, int depth, bool bracketed);
    bool parseImage(FieldValue& v, const std::string& name);

    // ---- skipping ------------------------------------------------------------------------------------------
    bool skipped(const std::optional<SkipProblem>& problem);
    // A field that `owner` (a node type, or "PROTO name") does not have. X3D's metadata is common in files
    // translated from X3D and says nothing about geometry, so it is counted and reported once per file (see
    // run()); any other name is reported where it stands. The value is skipped either way.
    bool skipForeignField(const Scope& scope, const std::string& name, const std::string& owner, SourcePos pos);

    std::size_t m_bomLength;  // initialised before m_lex, which starts after it
    Lexer m_lex;
    Input& m_input;
    const std::string& m_path;
    const ParseOptions& m_options;
    Diagnostics& m_diagnostics;
    bool m_failed = false;
    FieldKind m_pendingKind = FieldKind::Field;
    std::vector<float> m_floatScratch;
    std::vector<std::int32_t> m_intScratch;
    std::unordered_set<std::string> m_warnedProtos;
    std::vector<std::string> m_defining;  // DEF names whose nodes are being parsed
    // PROTO expansion copies bodies while parsing; ParseOptions bound what a hostile file can make it copy.
    std::size_t m_expandedNodes = 0;
    std::size_t m_expandedValues = 0;
    std::unordered_map<const ProtoDecl*, ProtoBodySize> m_bodySizes;
    std::size_t m_metadataCount = 0;
    std::size_t m_metadataWarning = 0;  // index in m_diagnostics of the one warning about them
};

}  // namespace fdp::vrml::parsing
