grammar Ntl;
// placeholder, replaced by the parse stage owner
file_ : EOF ;
WS : [ \t\r\n]+ -> skip ;
