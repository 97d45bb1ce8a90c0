<!-- extends names a file relative to this one; a missing file, a file that is not a task and an
     empty name are errors at the <task> line.
     expect: 5: cannot read the task it extends, 'bases/no_such_task.xml': no such file
-->
<task extends="bases/no_such_task.xml" name="extends_missing_base"/>
