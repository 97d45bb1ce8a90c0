<!-- extends chains at most 8 files deep (bases/deep_1.xml extends deep_2.xml ... deep_9.xml).
     expect: bases/deep_8.xml:2: tasks extend each other more than 8 deep (extends_too_deep.xml -> bases/deep_1.xml -> bases/deep_2.xml -> bases/deep_3.xml -> bases/deep_4.xml -> bases/deep_5.xml -> bases/deep_6.xml -> bases/deep_7.xml -> bases/deep_8.xml -> bases/deep_9.xml) (extend the task that has what you need directly)
-->
<task extends="bases/deep_1.xml" name="extends_too_deep"/>
