<!-- The far end of the chain extends_too_deep.xml follows (never read: the chain is too deep). -->
<task/>
