<?xml version="1.0" encoding="UTF-8" ?>
<!-- A Fast DDS XML profile for tests/test_network.cpp: every mrp publisher and subscriber in the
     DDS partition "blue", so participants without this profile do not match them. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <publisher profile_name="mrp_blue_publisher" is_default_profile="true">
      <qos>
        <partition>
          <names>
            <name>blue</name>
          </names>
        </partition>
      </qos>
    </publisher>
    <subscriber profile_name="mrp_blue_subscriber" is_default_profile="true">
      <qos>
        <partition>
          <names>
            <name>blue</name>
          </names>
        </partition>
      </qos>
    </subscriber>
  </profiles>
</dds>
