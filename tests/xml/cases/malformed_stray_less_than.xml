<!-- A literal '<' in text must be written &lt;.
     expect: 5: malformed XML: cannot read the markup here (a '<' in text is written &lt;; element names start with a letter)
-->
<task name="stray">
  gain < 1
</task>
