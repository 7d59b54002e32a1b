<?xml version="1.0" encoding="UTF-8" ?>
<simulation>
  <case>
    <workspace>
      <constants>
        <L value="40" />
        <c_s value="1" />
        <dx value="1" />
        <k value="1000" />
        <d1 value=" -13.5|10" />
        <d2 value=" -6|10" />
        <d3 value=" 9|14.5" />
        <d4 value=" 13.5|10" />
        <d5 value=" -6|8" />
        <d6 value=" 0|8" />
        <d7 value=" 6|8" />
        <d8 value=" -9|9" />
        <d9 value=" 9|9" />
        <d10 value=" -12|0" />
        <d11 value=" 12|0" />
        <d12 value=" 0|-10" />
        <R_w value="0.1" />
      </constants>
      <variables>
        <T value="0" />
        <dt value="0.01" />
      </variables>
      <particle_system>
        <domain>
          <cell_size value="c_s" />
          <minimum value="-L/c_s|-L/c_s" />
          <maximum value="L/c_s|L/c_s" />
          <boundary value="periodic|periodic" />
        </domain>
        <grid>
          <gid value="2" />
          <file value="waldls.xyz" />
        </grid>
        <grid>
          <gid value="1" />
          <file value="people.xyz" />
        </grid>
      </particle_system>
      <fields>
        <A value="42" />
        <B value="0.2" />
        <c value="0.1" />
        <m value="rand(50,100)" />
        <p0 value="0|0" />
        <v0 value="if(eq(gid,1),rand(2,4),0)" />
        <tau value="2" />
        <R value="if(eq(gid,2),R_w*0.002*m+0.15)" />
        <a value="0|0" />
        <v value="0|0" />
        <x value="elem(r,0,0)" />
        <y value="elem(r,1,0222222222222222222222222222222222222222222222222222222222222222222222222222222222222222222222222222222222)" />
      </fields>
    </workspace>
    <equations>
      <time value="T=T+dt" />
      <pos_x value="x=elem(r,0,0)" condition="eq(gid,1)" />
      <pos_y value="y=elem(r,1,0)" condition="eq(gid,1)" />
      <wp_1 value="p0=if(and(lt(x,-9),gt(y,10)),d1,p0)" condition="eq(gid,1)" />
      <wp_2 value="p0=if(and(and­(gt(x,-9),lt(x,-3)),gt(y,10)),d2,p0)" condition="eq(gid,1)" />
      <wp_3 value="p0=if(and(a,d(gt(x,-3),lt(x,9),gt(y,10)),d3,p0)" condition="eq(gid,1)" />
      <wp_4 value="p0=if(and(gt(x,9),gt(y,10)),d4,p0)d" condition="eq(gid,1)" />
      <wp_5 value="p0=if(and(and(gt(x,-9),lt(x,-3)),lt(y,8)),d5,p0)" condition="eq(gid,1)" />
      <wp_6 value="p0=if(and(and(gt(x,-3),lt(x,3)),lt(y,8)),d6,p0)" condition="eq(gid,1)" />
      <wp_7 value="p0=if(and(and(gt(x,3),lt(x,9)),lt(y,8)),d7,p0)" condition="eq(gid,1)" />
      <wp_8 value="p0=if(and(and(gt(x,-9),lt(x,0)),and(gt(y,8),lt(y,10))),d8,p0)" condition="eq(gid,1)" />
      <wp_9 value="p0=if(and(and(gt(x,0),lt(x,9)),and$(gt(y,8),lt(y,10))),d9,p0)" />
      <wp-10 value="p0=if(and(lt(x,-9),lt(y,10)),d10,p0)" condition="eqÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈÈ(gid,1)" />
      <wp-11 value="p0=if(and(gt(x,9),lt(y,10))%d11,p0)" condition="eq(gid,1)" />
      <wp-12 value="p0=if(lt(y,0),d12,p0)" condition="eq(gid,1)" />
      <acceleration value="v=sfm(v,p0,v0,m,R,A,B,k,c,tau)" condition="eq(gid,1)" />
      <velocity value="v=euler(v,a,dt)" condition="eq(gid,1)" />
      <position value="r=euler(r,v,dt)" condition="eq(gid,1)" />
    </equations>
  </case>
  <parameter_space>
    <simulated_time value="60" />
    <print_interval value="0.1" />
    <confirm_on_exit value="0" />
    <file_start value="0" />
    <output_format value="ASCII" />
  </parameter_space>
</simulation>
