<?xml version="1.0" encoding="utf-8"?>
<!-- trispace test fixture: several cable sets; the default one has a two-point cable, a cable
     through three points on three bodies, and cables referenced to the centre of mass. -->
<cables default_cable_set="main">
  <cable_set id="main">
    <cable_ideal name="Cable 1" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>100</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-1.0 nan 2.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.1 0.0 0.1</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="through three" attachment_reference="joint">
      <properties>
        <force_min>2.5</force_min>
        <force_max>50</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 2.0</location>
        </attachment>
        <attachment>
          <link>2</link>
          <location>0.0 0.2 0.01</location>
        </attachment>
        <attachment>
          <link>3</link>
          <location>0.0 0.1 0.01</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="at com" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 2.0</location>
        </attachment>
        <attachment>
          <link>11</link>
          <location>0.01 0.02 0.03</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 1" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>8</link>
          <location>0.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>9</link>
          <location>0.05 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  <cable_set id="pulleys">
    <cable_ideal name="with pulley" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>100</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0 0 2</fixed_location>
          <pulley_radius>0.05</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.1 0.0 0.1</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  <cable_set id="springs">
    <cable_vsd_polynomial name="spring" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>100</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0 0 2</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.1 0.0 0.1</location>
        </attachment>
      </attachments>
    </cable_vsd_polynomial>
  </cable_set>
  <cable_set id="single">
    <cable_ideal name="only" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>10</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0 0 2</location>
        </attachment>
        <attachment>
          <link>13</link>
          <location>0 0 0.04</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>
