<!-- expect: /root/Liver/Visu: bad value for 'gravity' -->
<Node name="root">
  <Node name="Liver">
    <Node name="Visu" gravity="0 -9.81"/>
  </Node>
</Node>
