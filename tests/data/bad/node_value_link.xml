<!-- expect: /root: unresolved link dt="@.01" -->
<!-- Found by the fuzzer: a value link on a node attribute, which once escaped the error report. -->
<Node name="root" dt="@.01"/>
