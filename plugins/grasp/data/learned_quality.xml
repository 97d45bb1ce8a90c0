<?xml version="1.0"?>
<!-- Learned grasp quality (docs/grasp-search.md, "Learned quality"), written by agarre-grasp-quality-fit from 714 trials of 24 classes. -->
<quality_model version="1">
    <intercept value="-0.12535351582489779"/>
    <term feature="q_alpha" mean="0.35999713903459662" scale="0.22353036579950447" weight="0.18051161730459009"/>
    <term feature="q_beta" mean="0.47634381453214308" scale="0.45834237876127198" weight="-0.22084810457911261"/>
    <term feature="q_gamma" mean="2.5679462359409557" scale="2.0697629244619278" weight="-1.0891638957848024"/>
    <term feature="failing" mean="0.7857142857142857" scale="0.62241249599224868" weight="-0.39514818756105136"/>
    <term feature="opening_rel" mean="0.42184176760474196" scale="0.30123530744915372" weight="1.3050081657695831"/>
    <term feature="size_rel" mean="0.82254923953031212" scale="0.18631101214344623" weight="-1.5284084488882783"/>
    <term feature="opening_over_size" mean="0.49694584972942746" scale="0.32097932776859289" weight="-0.5504191592832014"/>
    <split train="Bone Glas apple beetle brick camel cellular_phone children cup device0 device4 device6 dog face fork frog horse jar octopus personal_car sea_snake spoon tree turtle" test="Heart bird carriage classic device2 device8 flatfish hammer lizzard rat stef"/>
    <fit trials="714" held="356" l2="1" beats_hand_set_on_test="no"/>
</quality_model>
