// The grammar of `.ntl` (docs/language.md).
//
// How it is driven (nautc/parse/): the file is lexed into the token types below (by a hand-written
// lexer that is tested to agree with NtlLexer, which is too slow for 10 MB inputs), then a token
// pre-scan hides newlines inside ( ) and [ ], checks bracket balance and nesting depth, and cuts
// the file into top-level statements; each is parsed with the `chunk` rule, ended by END. The
// lexer never fails: unknown characters, unterminated strings and comments, malformed numbers are
// tokens of their own that the pre-scan reports. Fixed words that are not keywords (lattice,
// file, snapshot, gid, antisymmetric, scalar/vector/matrix, output formats, `t` in
// `run until t >= E`, `cell` in `within cell`, `i`/`j` in subscripts, domain keys, lattice
// argument names) are parsed as ID and checked by the AST builder.
grammar Ntl;

// ---------------------------------------------------------------- statements

/// The parser's tokens: END ends each top-level statement (the pre-scan inserts it).
tokens { END }

/// One top-level statement, as cut out by the pre-scan.
chunk : statement END ;

statement
  : dimensionsStmt
  | useStmt
  | seedStmt
  | globalStmt
  | fieldStmt
  | domainStmt
  | particlesStmt
  | fnStmt
  | pairStmt
  | stepStmt
  | runStmt
  | outputStmt
  ;

dimensionsStmt : DIMENSIONS NUMBER ;
useStmt        : USE ID ;
seedStmt       : SEED expr ;
globalStmt     : kind=(CONST | PARAM | VAR) binding (',' binding)* ;
binding        : ID '=' expr ;
fieldStmt      : FIELD name=ID (':' shape=ID)? '=' expr (flag=ID)? ;

domainStmt     : DOMAIN '{' (sep | domainEntry | domainJunk)* '}' ;
domainEntry    : ID '=' expr ;
domainJunk
  : (~(ID | NL | ';' | '{' | '}' | END | '+' | '-' | '*' | '/' | '^' | '<' | '<=' | '>' | '>='
      | '==' | '!=' | AND | OR | '?' | ':' | '.' | '(' | '[' | ',' | WHERE) | braceGroup)
    junkRest
  ;

particlesStmt  : PARTICLES name=ID '=' source=ID '(' sourceArgs? ')' (gid=ID '=' expr)? ;
sourceArgs     : STRING | namedArg (',' namedArg)* ;
namedArg       : ID '=' expr ;

fnStmt         : FN ID '(' idList? ')' '=' expr ;
idList         : ID (',' ID)* ;

pairStmt
  : PAIR name=ID '(' idList? ')' (':' shape=ID)? WITHIN (ALL | within=expr) (INCLUDING SELF)?
    '{' (sep | pairItem)* '}' (PLUS plus=expr)?
  ;
pairItem
  : LET ID '=' expr   # pairLet
  | SUM expr          # pairSum
  | pairJunk          # pairOther
  ;
pairJunk
  : (~(LET | SUM | NL | ';' | '{' | '}' | END | '+' | '-' | '*' | '/' | '^' | '<' | '<='
      | '>' | '>=' | '==' | '!=' | AND | OR | '?' | ':' | '.' | '(' | '[' | ',' | WHERE)
     | braceGroup)
    junkRest
  ;

stepStmt       : STEP '{' (sep | equation | stepJunk)* '}' ;
equation       : first=ID (':' second=ID)? '=' rhs=expr (WHERE cond=expr)? ;
stepJunk
  : (~(ID | NL | ';' | '{' | '}' | END | '+' | '-' | '*' | '/' | '^' | '<' | '<=' | '>' | '>='
      | '==' | '!=' | AND | OR | '?' | ':' | '.' | '(' | '[' | ',' | WHERE) | braceGroup)
    junkRest
  ;

runStmt        : RUN (UNTIL ID '>=' expr | FOR expr STEPS) ;
outputStmt     : OUTPUT EVERY expr (AS format=ID)? (FIELDS idList)? ;

sep : NL | ';' ;

/// The rest of a line that cannot start an item of a block (`*Junk` above); the builder reports
/// it. Braces inside it must balance. A junk line never starts with a token that could continue
/// an expression (an operator, '.', '(', '[', ',', 'where'), so that the parser never takes the
/// end of an item for the start of junk.
junkRest : (~(NL | ';' | '{' | '}' | END) | braceGroup)* ;
braceGroup : '{' (~('{' | '}' | END) | braceGroup)* '}' ;

// ---------------------------------------------------------------- expressions

/// Lowest precedence last: c ? a : b, or, and, not, comparisons, + -, * /, unary -, ^, postfix.
expr
  : postfix                                                  # atomExpr
  | <assoc=right> lhs=expr op='^' rhs=expr                   # binaryExpr
  | op='-' operand=expr                                      # unaryExpr
  | lhs=expr op=('*' | '/') rhs=expr                         # binaryExpr
  | lhs=expr op=('+' | '-') rhs=expr                         # binaryExpr
  | lhs=expr op=('<' | '<=' | '>' | '>=' | '==' | '!=') rhs=expr  # binaryExpr
  | op=NOT operand=expr                                      # unaryExpr
  | lhs=expr op=AND rhs=expr                                 # binaryExpr
  | lhs=expr op=OR rhs=expr                                  # binaryExpr
  | <assoc=right> cond=expr '?' then=expr ':' otherwise=expr # conditionalExpr
  ;

postfix : primary postfixOp* ;
postfixOp
  : '.' ID                       # memberOp
  | '(' (expr (',' expr)*)? ')'  # callOp
  | '[' expr ']'                 # subscriptOp
  ;

primary
  : NUMBER                          # numberLit
  | (TRUE | FALSE)                  # boolLit
  | (ID | SUM)                      # nameRef
  | '(' expr ')'                    # parenExpr
  | '[' expr (',' expr)* ']'        # vectorLit
  ;

// ---------------------------------------------------------------- lexer

DIMENSIONS : 'dimensions' ;
USE        : 'use' ;
SEED       : 'seed' ;
CONST      : 'const' ;
PARAM      : 'param' ;
VAR        : 'var' ;
FIELD      : 'field' ;
DOMAIN     : 'domain' ;
PARTICLES  : 'particles' ;
FN         : 'fn' ;
PAIR       : 'pair' ;
STEP       : 'step' ;
RUN        : 'run' ;
OUTPUT     : 'output' ;
LET        : 'let' ;
SUM        : 'sum' ;
WITHIN     : 'within' ;
INCLUDING  : 'including' ;
SELF       : 'self' ;
PLUS       : 'plus' ;
WHERE      : 'where' ;
UNTIL      : 'until' ;
EVERY      : 'every' ;
AS         : 'as' ;
FIELDS     : 'fields' ;
AND        : 'and' ;
OR         : 'or' ;
NOT        : 'not' ;
TRUE       : 'true' ;
FALSE      : 'false' ;
FOR        : 'for' ;
STEPS      : 'steps' ;
ALL        : 'all' ;

ID : [A-Za-z_] [A-Za-z0-9_]* ;

NUMBER : DIGITS ('.' DIGITS?)? EXPONENT? | '.' DIGITS EXPONENT? ;
/// A number whose exponent has no digits (`1e`, `2.5E+`): reported by the pre-scan.
BAD_NUMBER : (DIGITS ('.' DIGITS?)? | '.' DIGITS) [eE] [+-]? ;
fragment DIGITS : [0-9]+ ;
fragment EXPONENT : [eE] [+-]? DIGITS ;

STRING : '"' (~["\\\r\n] | '\\' ~[\r\n])* '"' ;
UNTERMINATED_STRING : '"' (~["\\\r\n] | '\\' ~[\r\n])* '\\'? ;

LINE_COMMENT : '//' ~[\r\n]* -> channel(HIDDEN) ;
BLOCK_COMMENT : '/*' .*? '*/' -> channel(HIDDEN) ;
/// A `/*` never closed: its text never contains `*/` and runs to the end of the file.
UNTERMINATED_COMMENT : '/*' (~'*' | '*'+ ~[*/])* '*'* EOF ;

NL : '\r'? '\n' ;
WS : [ \t\f\r]+ -> skip ;

LE : '<=' ;
GE : '>=' ;
EQ : '==' ;
NE : '!=' ;
LT : '<' ;
GT : '>' ;
ADD : '+' ;
SUB : '-' ;
MUL : '*' ;
DIV : '/' ;
POW : '^' ;
QUESTION : '?' ;
COLON : ':' ;
ASSIGN : '=' ;
COMMA : ',' ;
DOT : '.' ;
SEMI : ';' ;
LPAREN : '(' ;
RPAREN : ')' ;
LBRACK : '[' ;
RBRACK : ']' ;
LBRACE : '{' ;
RBRACE : '}' ;

/// Any other character (reported by the pre-scan, then dropped).
ERROR_CHAR : . ;
