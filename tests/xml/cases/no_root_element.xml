<!-- A file with nothing but this comment.
     expect: 1: the file has no root element
-->
